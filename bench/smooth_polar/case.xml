<?xml version="1.0" encoding="UTF-8"?>
<!--
  The thesis Listing 3.1 propeller (cases/thesis_listing31) with an analytic, infinitely
  differentiable polar (analytic.polar, written by make_polar.py) in place of the XFOIL one: the
  bench times the direct model on it as well, to show what the integrands' smoothness costs
  (README, "Benchmark"). Not a real airfoil; no result of this case is physics.
-->
<Propeller name="Thesis Listing 3.1 propeller, analytic smooth polar">
  <PropGeometry bladeCount="4" hubRadius="0.316" tipRadius="1.625" radialCoordinate="ndr">
    <ChordTable>
      0.0 0.20
      0.2 0.21
      0.4 0.21
      0.6 0.20
      0.8 0.16
      0.9 0.10
      1.0 0.03
    </ChordTable>
    <TwistTable>
      0.00000 31.36172
      0.05000 28.35911
      0.10000 25.52169
      0.15000 22.85904
      0.20000 20.37550
      0.25000 18.07110
      0.30000 15.94241
      0.40000 12.18660
      0.50000 9.04308
      0.60000 6.43656
      0.70000 4.29262
      0.80000 2.54333
      0.90000 1.12933
      1.00000 0.00000
    </TwistTable>
  </PropGeometry>
  <AirfoilSet>
    <CoefTable ndr="0.0" fileName="analytic.polar"/>
  </AirfoilSet>
</Propeller>

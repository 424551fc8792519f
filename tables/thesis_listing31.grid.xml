<?xml version="1.0" encoding="UTF-8"?>
<!-- The bundled default table: the thesis Listing 3.1 propeller (cases/thesis_listing31), table
     format version 2. Steady over (J_axial, pitch, J_cross) = J (cos theta, sin theta): every
     inflow direction up to theta = 90 deg (the disk edgewise to the flow), J from 0 (static
     thrust) to 3.2 (beyond windmilling at every pitch), with breakpoints placed for the target
     error; unsteady over the axes given here, refined for their own target error within a budget
     of 10000 points, and freq. Built by scripts/run_demo.sh. -->
<TableGrid name="thesis listing 3.1, default">
  <Axis name="J_axial"><Range start="0" stop="3.2" step="0.4"/></Axis>
  <Axis name="pitch_deg"><Range start="15" stop="45" step="7.5"/></Axis>
  <Axis name="J_cross"><Range start="0" stop="3.2" step="0.4"/></Axis>
  <Axis name="freq"><Range start="0" stop="3" step="0.5"/></Axis>
  <Options tolerance="1e-4" phaseLag="false" tables="steady unsteady" unsteadyTolerance="1e-3" targetError="0.0025"
           maxPoints="60000" unsteadyTargetError="0.02" unsteadyMaxPoints="10000"/>
</TableGrid>

<?xml version="1.0" encoding="UTF-8"?>
<!-- The bundled default table: the thesis Listing 3.1 propeller (cases/thesis_listing31),
     steady over (J, pitch, alpha, beta) and unsteady over (J, pitch, alpha, freq).
     Built by scripts/run_demo.sh in about ten seconds on a 2-core machine. -->
<TableGrid name="thesis listing 3.1, default">
  <Axis name="J"><Range start="0.2" stop="2.0" step="0.2"/></Axis>
  <Axis name="pitch_deg"><Range start="15" stop="45" step="7.5"/></Axis>
  <Axis name="alpha_deg"><Range start="0" stop="20" step="5"/></Axis>
  <Axis name="beta_deg"><Range start="-10" stop="10" step="5"/></Axis>
  <Axis name="freq"><Range start="0" stop="3" step="0.5"/></Axis>
  <Options tolerance="1e-4" phaseLag="false" tables="steady unsteady"/>
</TableGrid>

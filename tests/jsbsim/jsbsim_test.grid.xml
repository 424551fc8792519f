<?xml version="1.0" encoding="UTF-8"?>
<!-- The grid of the JSBSim test: the thesis Listing 3.1 propeller with both signs of alpha and
     beta (the export uses alpha >= 0 and the rotational symmetry; the runtime checks it). -->
<TableGrid name="thesis listing 3.1, JSBSim test">
  <Axis name="J"><Range start="0.6" stop="1.2" step="0.15"/></Axis>
  <Axis name="pitch_deg"><Values>20 25 30</Values></Axis>
  <Axis name="alpha_deg"><Values>-10 -5 0 5 10</Values></Axis>
  <Axis name="beta_deg"><Values>-5 0 5</Values></Axis>
  <Options tolerance="1e-4" phaseLag="false" tables="steady"/>
</TableGrid>

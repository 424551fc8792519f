<?xml version="1.0" encoding="UTF-8"?>
<!-- A grid for the kill-and-resume test: long enough (a few seconds) to be interrupted. -->
<TableGrid name="thesis listing 3.1, resume test">
  <Axis name="J"><Range start="0.4" stop="1.6" step="0.05"/></Axis>
  <Axis name="pitch_deg"><Values>20 25 30</Values></Axis>
  <Axis name="alpha_deg"><Values>0 5 10 15</Values></Axis>
  <Axis name="beta_deg"><Values>0 5</Values></Axis>
  <Options tolerance="1e-6" tables="steady"/>
</TableGrid>

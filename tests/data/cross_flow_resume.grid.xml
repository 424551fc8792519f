<?xml version="1.0" encoding="UTF-8"?>
<!-- A table of format version 2 that takes a few seconds to generate, both placements: the
     kill-and-resume and MPI tests (tests/table/table_tests.sh). -->
<TableGrid name="thesis listing 3.1, cross-flow test">
  <Axis name="J_axial"><Range start="0" stop="1.6" step="0.4"/></Axis>
  <Axis name="pitch_deg"><Values>20 30</Values></Axis>
  <Axis name="J_cross"><Values>0 0.4 0.8 1.0 1.2</Values></Axis>
  <Axis name="freq"><Values>0 1</Values></Axis>
  <Options tolerance="1e-4" unsteadyTolerance="1e-3" tables="steady unsteady" targetError="0.005"
           unsteadyTargetError="0.05"/>
</TableGrid>

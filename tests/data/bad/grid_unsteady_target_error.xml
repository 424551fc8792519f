<TableGrid name="bad">
  <Axis name="J_axial"><Values>0 0.5 1.0</Values></Axis>
  <Axis name="pitch_deg"><Values>20 30</Values></Axis>
  <Axis name="J_cross"><Values>0 0.5</Values></Axis>
  <Axis name="freq"><Values>0 1</Values></Axis>
  <Options tables="steady unsteady" unsteadyTargetError="2"/>
</TableGrid>

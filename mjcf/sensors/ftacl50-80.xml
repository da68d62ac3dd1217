<mujocoinclude>
  <!-- Schunk FTACL 50-80 between the RX60 flange and the tool. Diameter 164 mm
       (thesis Fig. 6.1); height 60 mm and masses are estimates. The sensing
       plane splits the sensor into an arm-side half (on the flange) and a
       tool-side half, which belongs to the dead load of thesis section 6.2. -->
  <geom name="ftacl_arm_side" class="ft_sensor" size="0.082 0.015" pos="0 0 0.015" mass="0.6"/>
  <body name="ftacl_tool_side" pos="0 0 0.030">
    <site name="ftacl_frame" pos="0 0 0" size="0.006" group="5"/>
    <geom name="ftacl_tool_side" class="ft_sensor" size="0.082 0.015" pos="0 0 0.015" mass="0.4"/>
    <geom name="ftacl_adapter" class="ft_sensor" material="rx60_dark" size="0.045 0.005" pos="0 0 0.035" mass="0.1"/>
    <body name="tool_mount" pos="0 0 0.040">
      <!--@tool-->
    </body>
  </body>
</mujocoinclude>

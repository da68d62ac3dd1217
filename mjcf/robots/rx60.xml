<mujocoinclude>
  <!-- Staubli RX60 (standard arm), built from the Craig (modified) DH table of
       the Staubli manual D28045004E: each body sits at RotX(alpha) TransX(a)
       TransZ(d) RotZ(offset) of its parent and turns about its own Z axis, so
       joint angle 0 here is the DH angle theta - offset. The frame of this
       fragment is the robot base frame (mounting face); J2 is 0.341 m above it.
       Link masses split the 44 kg arm mass: an estimate (docs/models.md). -->
  <body name="rx60_base" pos="0 0 0">
    <geom name="rx60_base_housing" class="rx60_wrist" size="0.1 0.11" pos="0 0 0.11" mass="12"/>
    <geom name="rx60_base_ring" class="rx60_wrist" material="rx60_dark" size="0.105 0.006" pos="0 0 0.006" mass="0.1"/>
    <body name="rx60_link1" pos="0 0 0.341">
      <joint name="rx60_j1" class="rx60_link" range="-2.792526803190927 2.792526803190927"/>
      <geom name="rx60_link1_column" class="rx60_wrist" size="0.09 0.06" pos="0 0 -0.06" mass="7"/>
      <geom name="rx60_link1_shoulder" class="rx60_wrist" size="0.085 0.06" pos="0 0.02 0" quat="0.7071067811865476 0.7071067811865476 0 0" mass="3"/>
      <body name="rx60_link2" pos="0 0.049 0" quat="0.5 -0.5 -0.5 -0.5">
        <joint name="rx60_j2" class="rx60_link" range="-2.2252947962927703 2.2252947962927703"/>
        <geom name="rx60_link2_hub" class="rx60_wrist" size="0.075 0.045" pos="0 0 0.01" mass="2"/>
        <geom name="rx60_link2_arm" class="rx60_link" fromto="0.03 0 0.02 0.26 0 0.02" size="0.06" mass="9"/>
        <body name="rx60_link3" pos="0.29 0 0" quat="0.7071067811865476 0 0 -0.7071067811865476">
          <joint name="rx60_j3" class="rx60_link" range="-2.3474678439323733 2.3474678439323733"/>
          <geom name="rx60_link3_hub" class="rx60_wrist" size="0.065 0.04" pos="0 0 0.02" mass="2.5"/>
          <geom name="rx60_link3_forearm" class="rx60_link" fromto="0 0.06 0.0 0 0.2 0.0" size="0.05" mass="4.5"/>
          <body name="rx60_link4" pos="0 0.31 0" quat="0.7071067811865476 -0.7071067811865476 0 0">
            <joint name="rx60_j4" class="rx60_wrist" range="-4.71238898038469 4.71238898038469"/>
            <geom name="rx60_link4_sleeve" class="rx60_link" fromto="0 0 -0.1 0 0 -0.05" size="0.045" mass="2"/>
            <body name="rx60_link5" pos="0 0 0" quat="0.7071067811865476 0.7071067811865476 0 0">
              <joint name="rx60_j5" class="rx60_wrist" range="-1.911135530933791 2.1031217486531673"/>
              <geom name="rx60_link5_hub" class="rx60_wrist" size="0.042 0.045" mass="1.5"/>
              <body name="rx60_link6" pos="0 0 0" quat="0 0 0.7071067811865476 0.7071067811865476">
                <joint name="rx60_j6" class="rx60_wrist" range="-4.71238898038469 4.71238898038469"/>
                <geom name="rx60_link6_flange" class="rx60_wrist" material="rx60_dark" size="0.032 0.0125" pos="0 0 0.0525" mass="0.4"/>
                <site name="rx60_flange" pos="0 0 0.065" size="0.005" group="5"/>
                <body name="rx60_tool_mount" pos="0 0 0.065">
                  <!--@tool-->
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujocoinclude>

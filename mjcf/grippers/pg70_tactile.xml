<!-- The reference copy of the PG70 with the five-sided fingers: the workcell builds the part
     in C++ (sim/workcell.cpp, the plain PG70 of grippers/pg70.xml with the fingers of
     sim/model_tactile.cpp), and test_model_parts and test_workcell_spec check, to the bit, that
     it compiles as this text does. Not read by oacbench itself. -->
<mujocoinclude>
  <!-- Schunk PowerCube PG70 parallel gripper with the five-sided tactile fingers. Body 80 x 100 x 93 mm, 1.4 kg;
       two prismatic fingers, 0-34 mm each (0-68 mm opening), 20 mm thick along
       the closing direction (X), 30 mm wide, 60 mm long. The TCP frame lies
       18 mm from the finger ends with Z along the fingers and X joining them
       (thesis Fig. 5.2). -->
  <body name="pg70" pos="0 0 0">
    <geom name="pg70_housing" class="pg70_body" size="0.040 0.050 0.0465" pos="0 0 0.0465" mass="1.3"/>
    <geom name="pg70_rail" class="pg70_body" material="rx60_dark" size="0.045 0.018 0.004" pos="0 0 0.089" mass="0.02"/>
    <site name="tcp" pos="0 0 0.135" size="0.004" rgba="1 0 0 1" group="5"/>
    <!--@payload-->
    <body name="pg70_finger_pos" pos="0 0 0.093">
      <joint name="pg70_finger_pos" class="pg70_finger" axis="1 0 0" damping="420"/>
      <inertial pos="0.013413592424242426 1.9250748801234095e-20 0.032257631515151534" quat="1 0 0 0" mass="0.06600000000000002" diaginertia="2.2772226688617088e-05 1.997555007387497e-05 7.804039104937882e-06"/>
      <geom name="pg70_finger_pos" class="tactile_tip" type="box" size="0.0117068 0.0184136 0.03" pos="0.0151203 0 0.03" mass="0.05"/>
      <geom name="tac_fpos_inner_0_tip" class="tactile_tip" type="sphere" size="0.006" pos="0.006 -0.005 0.037"/>
      <geom name="tac_fpos_inner_1_tip" class="tactile_tip" type="sphere" size="0.006" pos="0.006 0.005 0.037"/>
      <geom name="tac_fpos_inner_2_tip" class="tactile_tip" type="sphere" size="0.006" pos="0.006 -0.005 0.047"/>
      <geom name="tac_fpos_inner_3_tip" class="tactile_tip" type="sphere" size="0.006" pos="0.006 0.005 0.047"/>
    </body>
    <body name="pg70_finger_neg" pos="0 0 0.093">
      <joint name="pg70_finger_neg" class="pg70_finger" axis="-1 0 0"/>
      <inertial pos="-0.013413592424242426 1.9250748801234095e-20 0.032257631515151534" quat="1 0 0 0" mass="0.06600000000000002" diaginertia="2.2772226688617088e-05 1.997555007387497e-05 7.804039104937882e-06"/>
      <geom name="pg70_finger_neg" class="tactile_tip" type="box" size="0.0117068 0.0184136 0.03" pos="-0.0151203 0 0.03" mass="0.05"/>
      <geom name="tac_fneg_inner_0_tip" class="tactile_tip" type="sphere" size="0.006" pos="-0.006 -0.005 0.037"/>
      <geom name="tac_fneg_inner_1_tip" class="tactile_tip" type="sphere" size="0.006" pos="-0.006 0.005 0.037"/>
      <geom name="tac_fneg_inner_2_tip" class="tactile_tip" type="sphere" size="0.006" pos="-0.006 -0.005 0.047"/>
      <geom name="tac_fneg_inner_3_tip" class="tactile_tip" type="sphere" size="0.006" pos="-0.006 0.005 0.047"/>
    </body>
  </body>
</mujocoinclude>

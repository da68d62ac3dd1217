<mujocoinclude>
  <!-- Schunk PowerCube PG70 parallel gripper. Body 80 x 100 x 93 mm, 1.4 kg;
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
      <!-- The drive's velocity damping (400 N s/m on top of the guide's 20)
           lives here rather than in the controller: MuJoCo integrates joint
           damping implicitly, so it stays stable at any time step, where the
           same term in the control law (explicit) is unstable above ~1.5 ms
           for the jaw's 0.15 kg. -->
      <joint name="pg70_finger_pos" class="pg70_finger" axis="1 0 0" damping="420"/>
      <geom name="pg70_finger_pos" class="pg70_finger" size="0.010 0.015 0.030" pos="0.010 0 0.030" mass="0.05"/>
    </body>
    <body name="pg70_finger_neg" pos="0 0 0.093">
      <joint name="pg70_finger_neg" class="pg70_finger" axis="-1 0 0"/>
      <geom name="pg70_finger_neg" class="pg70_finger" size="0.010 0.015 0.030" pos="-0.010 0 0.030" mass="0.05"/>
    </body>
  </body>
</mujocoinclude>

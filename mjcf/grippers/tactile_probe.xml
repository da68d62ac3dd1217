<!-- Built by src/sim/model_tactile.cpp (mjSpec); this copy of the same part stays until the
     workcell builds it there, and test_model_parts checks that both compile alike. -->
<mujocoinclude>
  <!-- A single MicroNav element at the end of a rod ([D] §II: one element on one
       finger for the calibration; §III-A/B: one finger for the surface
       experiments). The element faces +z of the mount (the tool axis), N along +x. -->
  <body name="tactile_probe" pos="0 0 0">
    <geom name="probe_rod" type="box" size="0.005 0.005 0.030" pos="0 0 0.030" material="finger_dark" mass="0.05" contype="0" conaffinity="0" group="1"/>
    <geom name="tac_probe_0_package" type="box" size="0.005 0.005 0.0007" pos="0 0 0.0607" xyaxes="1 0 0 0 1 0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
    <geom name="tac_probe_0_tip" class="tactile_tip" type="mesh" mesh="micronav_tip" pos="0 0 0.0614" xyaxes="1 0 0 0 1 0"/>
    <site name="tac_probe_0" pos="0 0 0.0614" xyaxes="1 0 0 0 1 0" size="0.001" group="5"/>
  </body>
</mujocoinclude>

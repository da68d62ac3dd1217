<!-- Built by src/sim/model_tactile.cpp (mjSpec); this copy of the same part stays until the
     workcell builds it there, and test_model_parts checks that both compile alike. -->
<mujocoinclude>
  <!-- A tool carried without the arm: a free body welded to a mocap target
       that the experiment moves (a Cartesian velocity command to an ideal
       arm; docs/tactile.md says where this differs from the RX60). Its z axis,
       the tool axis, points down at the start, as the RX60's at home. -->
  <body name="mount_target" mocap="true" pos="0.45 0 0.10" quat="0 1 0 0">
    <geom name="mount_target" type="sphere" size="0.004" contype="0" conaffinity="0" group="5" rgba="0 1 0 0.3"/>
  </body>
  <body name="mount" pos="0.45 0 0.10" quat="0 1 0 0">
    <freejoint name="mount_free"/>
    <geom name="mount_flange" type="cylinder" size="0.03 0.006" material="ft_grey" mass="0.4" contype="0" conaffinity="0" group="1"/>
    <!--@tool-->
  </body>
</mujocoinclude>

<!-- Built by src/sim/model_tactile.cpp (mjSpec); this copy of the same part stays until the
     workcell builds it there, and test_model_parts checks that both compile alike. torquescale 52 makes the rotational rows as
     stiff as the translational ones under MuJoCo 4 (src/sim/model_tactile.cpp says why). -->
<mujocoinclude>
  <equality>
    <weld name="mount_weld" body1="mount_target" body2="mount" solref="0.002 1" solimp="0.95 0.99 0.001"
          torquescale="52"/>
  </equality>
</mujocoinclude>

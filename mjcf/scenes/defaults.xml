<mujocoinclude>
  <!-- Shared default classes of every oacbench workcell. Components use these
       classes rather than defaults of their own, because MuJoCo keeps a single
       default tree per model. -->
  <default>
    <default class="rx60_link">
      <geom type="capsule" material="rx60_cream" contype="1" conaffinity="1" condim="3" group="1"/>
      <joint type="hinge" axis="0 0 1" limited="true" damping="2" armature="0.3"/>
    </default>
    <default class="rx60_wrist">
      <geom type="cylinder" material="rx60_cream" contype="1" conaffinity="1" condim="3" group="1"/>
      <joint type="hinge" axis="0 0 1" limited="true" damping="0.5" armature="0.05"/>
    </default>
    <default class="ft_sensor">
      <geom type="cylinder" material="ft_grey" contype="1" conaffinity="1" condim="3" group="1"/>
    </default>
    <default class="pg70_body">
      <geom type="box" material="pg70_grey" contype="1" conaffinity="1" condim="3" group="1"/>
    </default>
    <default class="pg70_finger">
      <geom type="box" material="finger_dark" contype="1" conaffinity="1" condim="4" friction="0.4 0.02 0.001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
      <joint type="slide" axis="1 0 0" limited="true" range="0 0.034" damping="20" armature="0.1"/>
    </default>
    <!-- The MicroNav's rubber actuation tip (docs/tactile.md): rubber's friction,
         and its contact parameters are the contact's with whatever it touches:
         priority 1 (MuJoCo 4.1 dropped the per-geom solmix that did this, and
         averages the solref and solimp of equal-priority geoms). With priority
         the tip's friction and condim are the contact's too, not the larger
         of the two geoms'.
         Its compliance is not modelled: a soft MuJoCo contact is soft in the
         friction directions too (a lifted cup crept down at 1 mm/s with
         solimp 0.9-0.95); this is the fingers' and objects' stiff contact.
         No geom type here: each tip names its own (a mesh, a sphere or a box),
         and a default of type "mesh" without a mesh is a geom MuJoCo's XML
         writer cannot save, so mujoco-testxml aborted on every model. -->
    <default class="tactile_tip">
      <geom material="tactile_rubber" contype="1" conaffinity="1" condim="3" friction="1.0 0.005 0.0001" solref="0.004 1" solimp="0.99 0.995 0.001" priority="1" mass="0.0005" group="1"/>
    </default>
    <default class="object">
      <geom condim="4" friction="0.8 0.01 0.0005" solref="0.004 1" solimp="0.95 0.99 0.001" group="2"/>
    </default>
  </default>
</mujocoinclude>

<!-- The smallest case of docs/engine.md, "Resting contacts between boxes":
     a knife (two boxes, as the object set builds it) dropped with its blade
     across a thin plate on the foam floor, with the workcell's step, solver
     and the object and foam contact parameters. On MuJoCo 4.2.0's box-box
     primitive it never comes to rest; on the general convex collider (and on
     MuJoCo 2.2.2) it does. -->
<mujoco model="knife_across_plate">
  <option timestep="0.001" impratio="2" cone="elliptic" jacobian="sparse"/>
  <default>
    <default class="object">
      <geom condim="4" friction="0.8 0.01 0.0005" solref="0.004 1" solimp="0.95 0.99 0.001"/>
    </default>
  </default>
  <worldbody>
    <geom name="floor" type="plane" size="6 6 0.1" solref="0.02 0.9" solimp="0.7 0.95 0.01"/>
    <body name="plate" pos="0.10 0 0">
      <freejoint/>
      <geom class="object" type="box" size="0.075 0.03 0.0015" pos="0 0 0.0015" mass="0.08"/>
    </body>
    <body name="knife" pos="0 0 0.01" euler="0 -2 20">
      <freejoint/>
      <geom name="handle" class="object" type="box" size="0.0495 0.009 0.007" pos="-0.0605 0 0.007" friction="0.6" mass="0.0496"/>
      <geom name="blade" class="object" type="box" size="0.0655 0.01 0.001" pos="0.0445 0 0.001" friction="0.6" mass="0.0104"/>
    </body>
  </worldbody>
</mujoco>

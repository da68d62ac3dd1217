<mujocoinclude>
  <!-- Joint torque actuators; the joint-trajectory controller in src/robot
       closes the loop. Torque limits are estimates (docs/models.md). -->
  <actuator>
    <motor name="rx60_m1" joint="rx60_j1" ctrllimited="true" ctrlrange="-250 250"/>
    <motor name="rx60_m2" joint="rx60_j2" ctrllimited="true" ctrlrange="-350 350"/>
    <motor name="rx60_m3" joint="rx60_j3" ctrllimited="true" ctrlrange="-180 180"/>
    <motor name="rx60_m4" joint="rx60_j4" ctrllimited="true" ctrlrange="-60 60"/>
    <motor name="rx60_m5" joint="rx60_j5" ctrllimited="true" ctrlrange="-60 60"/>
    <motor name="rx60_m6" joint="rx60_j6" ctrllimited="true" ctrlrange="-30 30"/>
  </actuator>
  <sensor>
    <jointpos name="rx60_q1" joint="rx60_j1"/>
    <jointpos name="rx60_q2" joint="rx60_j2"/>
    <jointpos name="rx60_q3" joint="rx60_j3"/>
    <jointpos name="rx60_q4" joint="rx60_j4"/>
    <jointpos name="rx60_q5" joint="rx60_j5"/>
    <jointpos name="rx60_q6" joint="rx60_j6"/>
  </sensor>
</mujocoinclude>

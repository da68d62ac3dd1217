<mujoco model="oacbench_workcell">
  <!-- The start of every workcell model (src/sim/workcell.cpp builds the rest
       on it as an mjSpec): the compiler settings its parts are written for,
       and the shared default classes and assets. -->
  <compiler angle="radian" autolimits="true"/>
  <include file="defaults.xml"/>
  <include file="assets.xml"/>
</mujoco>

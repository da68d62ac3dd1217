<mujocoinclude>
  <!-- MuJoCo reports the force and torque the tool-side body receives from the
       arm side, in the sensor frame; src/robot/ft_sensor turns this into what
       the FTACL outputs (the load on the sensor) and adds its noise. -->
  <sensor>
    <force name="ftacl_force" site="ftacl_frame"/>
    <torque name="ftacl_torque" site="ftacl_frame"/>
  </sensor>
</mujocoinclude>

<mujocoinclude>
  <!-- One drive moves both jaws symmetrically, as in the PG70: the negative
       finger follows the positive one through an equality constraint. The
       force limit (grip force) and the jaw speed live in the controller. -->
  <equality>
    <joint name="pg70_coupling" joint1="pg70_finger_neg" joint2="pg70_finger_pos" polycoef="0 1 0 0 0" solref="0.004 1"/>
  </equality>
  <actuator>
    <motor name="pg70_drive" joint="pg70_finger_pos" ctrllimited="true" ctrlrange="-400 400"/>
  </actuator>
  <sensor>
    <jointpos name="pg70_jaw_pos" joint="pg70_finger_pos"/>
    <jointpos name="pg70_jaw_neg" joint="pg70_finger_neg"/>
  </sensor>
  <contact>
    <exclude body1="pg70" body2="pg70_finger_pos"/>
    <exclude body1="pg70" body2="pg70_finger_neg"/>
    <exclude body1="pg70_finger_pos" body2="pg70_finger_neg"/>
  </contact>
</mujocoinclude>

<!-- Built by src/sim/model_hand.cpp (mjSpec), which the workcell and the grasp evaluator use;
     this copy of the same part is the reference test_model_parts checks the builder against
     (both compile alike) and the MJCF the hand's own tests load. -->
<mujocoinclude>
  <asset>
    <material name="fsr_package" rgba="0.75 0.65 0.25 1" specular="0.3"/>
    <material name="tactile_rubber" rgba="0.08 0.08 0.09 1" specular="0.1"/>
  </asset>
  <!-- The real hand is fluidic with fewer actuators than joints. Ours: one actuator per
       finger on its proximal joint (5 actuators, 10 joints), the distal joint coupled 1:1
       to the proximal one by a joint equality (docs/boxes.md says why and what is chosen). -->
  <equality>
    <joint name="karlsruhe_thumb_coupling" joint1="karlsruhe_thumb_j1" joint2="karlsruhe_thumb_j0" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="karlsruhe_index_coupling" joint1="karlsruhe_index_j1" joint2="karlsruhe_index_j0" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="karlsruhe_middle_coupling" joint1="karlsruhe_middle_j1" joint2="karlsruhe_middle_j0" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="karlsruhe_ring_coupling" joint1="karlsruhe_ring_j1" joint2="karlsruhe_ring_j0" polycoef="0 1 0 0 0" solref="0.004 1"/>
    <joint name="karlsruhe_pinky_coupling" joint1="karlsruhe_pinky_j1" joint2="karlsruhe_pinky_j0" polycoef="0 1 0 0 0" solref="0.004 1"/>
  </equality>
  <actuator>
    <position name="karlsruhe_thumb" joint="karlsruhe_thumb_j0" kp="0.5" ctrlrange="0 1.5708" forcerange="-1 1"/>
    <position name="karlsruhe_index" joint="karlsruhe_index_j0" kp="0.5" ctrlrange="0 1.5708" forcerange="-1 1"/>
    <position name="karlsruhe_middle" joint="karlsruhe_middle_j0" kp="0.5" ctrlrange="0 1.5708" forcerange="-1 1"/>
    <position name="karlsruhe_ring" joint="karlsruhe_ring_j0" kp="0.5" ctrlrange="0 1.5708" forcerange="-1 1"/>
    <position name="karlsruhe_pinky" joint="karlsruhe_pinky_j0" kp="0.5" ctrlrange="0 1.5708" forcerange="-1 1"/>
  </actuator>
  <sensor>
    <jointpos name="karlsruhe_thumb_j0" joint="karlsruhe_thumb_j0"/>
    <jointpos name="karlsruhe_thumb_j1" joint="karlsruhe_thumb_j1"/>
    <jointpos name="karlsruhe_index_j0" joint="karlsruhe_index_j0"/>
    <jointpos name="karlsruhe_index_j1" joint="karlsruhe_index_j1"/>
    <jointpos name="karlsruhe_middle_j0" joint="karlsruhe_middle_j0"/>
    <jointpos name="karlsruhe_middle_j1" joint="karlsruhe_middle_j1"/>
    <jointpos name="karlsruhe_ring_j0" joint="karlsruhe_ring_j0"/>
    <jointpos name="karlsruhe_ring_j1" joint="karlsruhe_ring_j1"/>
    <jointpos name="karlsruhe_pinky_j0" joint="karlsruhe_pinky_j0"/>
    <jointpos name="karlsruhe_pinky_j1" joint="karlsruhe_pinky_j1"/>
  </sensor>
</mujocoinclude>

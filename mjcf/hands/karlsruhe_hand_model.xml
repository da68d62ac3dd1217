<mujoco model="karlsruhe_hand">
  <!-- The Karlsruhe hand alone as a model of its own, with the scene's default
       classes and materials it uses, for models built as specs to attach
       (the hand grasp evaluation, src/grasp/hand_evaluator.cpp): its body
       karlsruhe_hand with the actuators, sensors and couplings of
       karlsruhe_hand.top.xml. -->
  <compiler angle="radian" autolimits="true"/>
  <include file="../scenes/defaults.xml"/>
  <include file="../scenes/assets.xml"/>
  <worldbody>
    <include file="karlsruhe_hand.xml"/>
  </worldbody>
  <include file="karlsruhe_hand.top.xml"/>
</mujoco>

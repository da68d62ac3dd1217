<mujoco model="oacbench_classes">
  <!-- The scene's default classes alone: the start of a model of objects on
       their own (an object's surface, src/grasp/point_cloud.cpp), whose
       geoms take their contact parameters from class "object". -->
  <include file="defaults.xml"/>
</mujoco>

<!-- Built by src/sim/model_hand.cpp (mjSpec), which the workcell and the grasp evaluator use;
     this copy of the same part is the reference test_model_parts checks the builder against
     (both compile alike) and the MJCF the hand's own tests load. -->
<mujocoinclude>
  <!-- The Karlsruhe (ARMAR-III) five-finger right hand after Simox's ArmarIII-RightHand.xml
       (src/sim/model_hand.hpp says what is Simox's and what is ours). Hand base frame: z along
       the fingers, the palm facing -x, the fingers spread along +y. The grasp centre point
       (Simox's GCP R) is the site karlsruhe_gcp: its z is the approach direction. -->
  <body name="karlsruhe_hand" pos="0 0 0">
    <site name="karlsruhe_gcp" pos="-0.040 0.020 0.090" euler="0 -0.785398 0" size="0.004" rgba="1 0 0 1" group="5"/>
    <site name="tcp" pos="0 0 0.130" size="0.004" rgba="1 0 0 1" group="5"/>
    <geom name="karlsruhe_wrist" type="cylinder" size="0.030 0.018" pos="0 0.023 0.018" material="ft_grey" mass="0.10" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
    <body name="karlsruhe_palm1" pos="0 0 0.036">
      <geom name="karlsruhe_palm1" type="box" size="0.015 0.0465 0.014625" pos="-0.0027 0.023 0.014625" material="pg70_grey" mass="0.15" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
      <geom name="karlsruhe_thenar" type="box" size="0.01365 0.012 0.0095" pos="-0.03135 0 0.0235" material="pg70_grey" mass="0.03" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
      <body name="karlsruhe_palm2" pos="-0.0087 -0.0135 0.02925">
        <geom name="karlsruhe_palm2" type="box" size="0.015 0.0465 0.0202" pos="0.006 0.0365 0.0202" material="pg70_grey" mass="0.15" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
        <body name="karlsruhe_index_proximal" pos="0 0 0.0402">
          <joint name="karlsruhe_index_j0" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
          <geom name="karlsruhe_index_proximal" type="capsule" size="0.009" fromto="0 0 0 0 0 0.0402" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
          <body name="karlsruhe_index_distal" pos="0 0 0.0402">
            <joint name="karlsruhe_index_j1" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
            <geom name="karlsruhe_index_distal" type="box" size="0.009 0.009 0.016" pos="0 0 0.016" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
            <geom name="tac_index_tip_0_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_index_tip_0_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0142"/>
            <site name="tac_index_tip_0" pos="-0.0104 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_index_tip_1_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_index_tip_1_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0142"/>
            <site name="tac_index_tip_1" pos="-0.0104 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_index_tip_2_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_index_tip_2_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0242"/>
            <site name="tac_index_tip_2" pos="-0.0104 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_index_tip_3_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_index_tip_3_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0242"/>
            <site name="tac_index_tip_3" pos="-0.0104 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
          </body>
        </body>
        <body name="karlsruhe_middle_proximal" pos="0 0.027 0.0404">
          <joint name="karlsruhe_middle_j0" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
          <geom name="karlsruhe_middle_proximal" type="capsule" size="0.009" fromto="0 0 0 0 0 0.0402" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
          <body name="karlsruhe_middle_distal" pos="0 0 0.0402">
            <joint name="karlsruhe_middle_j1" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
            <geom name="karlsruhe_middle_distal" type="box" size="0.009 0.009 0.016" pos="0 0 0.016" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
            <geom name="tac_middle_tip_0_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_middle_tip_0_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0142"/>
            <site name="tac_middle_tip_0" pos="-0.0104 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_middle_tip_1_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_middle_tip_1_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0142"/>
            <site name="tac_middle_tip_1" pos="-0.0104 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_middle_tip_2_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_middle_tip_2_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0242"/>
            <site name="tac_middle_tip_2" pos="-0.0104 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_middle_tip_3_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_middle_tip_3_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0242"/>
            <site name="tac_middle_tip_3" pos="-0.0104 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
          </body>
        </body>
        <body name="karlsruhe_ring_proximal" pos="0 0.051 0.0404">
          <joint name="karlsruhe_ring_j0" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
          <geom name="karlsruhe_ring_proximal" type="capsule" size="0.009" fromto="0 0 0 0 0 0.0402" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
          <body name="karlsruhe_ring_distal" pos="0 0 0.0402">
            <joint name="karlsruhe_ring_j1" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
            <geom name="karlsruhe_ring_distal" type="box" size="0.009 0.009 0.016" pos="0 0 0.016" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
            <geom name="tac_ring_tip_0_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_ring_tip_0_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0142"/>
            <site name="tac_ring_tip_0" pos="-0.0104 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_ring_tip_1_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_ring_tip_1_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0142"/>
            <site name="tac_ring_tip_1" pos="-0.0104 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_ring_tip_2_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_ring_tip_2_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0242"/>
            <site name="tac_ring_tip_2" pos="-0.0104 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_ring_tip_3_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_ring_tip_3_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0242"/>
            <site name="tac_ring_tip_3" pos="-0.0104 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
          </body>
        </body>
        <body name="karlsruhe_pinky_proximal" pos="0 0.073 0.0404">
          <joint name="karlsruhe_pinky_j0" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
          <geom name="karlsruhe_pinky_proximal" type="capsule" size="0.009" fromto="0 0 0 0 0 0.0402" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
          <body name="karlsruhe_pinky_distal" pos="0 0 0.0402">
            <joint name="karlsruhe_pinky_j1" type="hinge" axis="0 -1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
            <geom name="karlsruhe_pinky_distal" type="box" size="0.009 0.009 0.016" pos="0 0 0.016" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
            <geom name="tac_pinky_tip_0_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_pinky_tip_0_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0142"/>
            <site name="tac_pinky_tip_0" pos="-0.0104 -0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_pinky_tip_1_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_pinky_tip_1_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0142"/>
            <site name="tac_pinky_tip_1" pos="-0.0104 0.005 0.0142" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_pinky_tip_2_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_pinky_tip_2_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 -0.005 0.0242"/>
            <site name="tac_pinky_tip_2" pos="-0.0104 -0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
            <geom name="tac_pinky_tip_3_package" type="box" size="0.005 0.005 0.0007" pos="-0.0097 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
            <geom name="tac_pinky_tip_3_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.00641355 0.005 0.0242"/>
            <site name="tac_pinky_tip_3" pos="-0.0104 0.005 0.0242" xyaxes="0 0 -1 -0 -1 -0" size="0.001" group="5"/>
          </body>
        </body>
      </body>
      <body name="karlsruhe_thumb_proximal" pos="-0.0489 0 0.02925">
        <joint name="karlsruhe_thumb_j0" type="hinge" axis="0 1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
        <geom name="karlsruhe_thumb_proximal" type="capsule" size="0.01" fromto="0 0 0 -0.0402 0 0" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
        <body name="karlsruhe_thumb_distal" pos="-0.0402 0 0">
          <joint name="karlsruhe_thumb_j1" type="hinge" axis="0 1 0" range="0 1.5708" damping="0.05" armature="0.0005"/>
          <geom name="karlsruhe_thumb_distal" type="box" size="0.016 0.009 0.009" pos="-0.016 0 0" material="finger_dark" mass="0.02" contype="2" conaffinity="1" condim="3" friction="0.5 0.005 0.0001" solref="0.004 1" solimp="0.95 0.99 0.001" group="1"/>
          <geom name="tac_thumb_tip_0_package" type="box" size="0.005 0.005 0.0007" pos="-0.0142 -0.005 0.0097" xyaxes="1 0 0 0 1 0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
          <geom name="tac_thumb_tip_0_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.0142 -0.005 0.00641355"/>
          <site name="tac_thumb_tip_0" pos="-0.0142 -0.005 0.0104" xyaxes="1 0 0 0 1 0" size="0.001" group="5"/>
          <geom name="tac_thumb_tip_1_package" type="box" size="0.005 0.005 0.0007" pos="-0.0142 0.005 0.0097" xyaxes="1 0 0 0 1 0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
          <geom name="tac_thumb_tip_1_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.0142 0.005 0.00641355"/>
          <site name="tac_thumb_tip_1" pos="-0.0142 0.005 0.0104" xyaxes="1 0 0 0 1 0" size="0.001" group="5"/>
          <geom name="tac_thumb_tip_2_package" type="box" size="0.005 0.005 0.0007" pos="-0.0242 -0.005 0.0097" xyaxes="1 0 0 0 1 0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
          <geom name="tac_thumb_tip_2_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.0242 -0.005 0.00641355"/>
          <site name="tac_thumb_tip_2" pos="-0.0242 -0.005 0.0104" xyaxes="1 0 0 0 1 0" size="0.001" group="5"/>
          <geom name="tac_thumb_tip_3_package" type="box" size="0.005 0.005 0.0007" pos="-0.0242 0.005 0.0097" xyaxes="1 0 0 0 1 0" material="fsr_package" contype="0" conaffinity="0" mass="0.0003" group="1"/>
          <geom name="tac_thumb_tip_3_tip" class="tactile_tip" contype="2" conaffinity="1" type="sphere" size="0.006" pos="-0.0242 0.005 0.00641355"/>
          <site name="tac_thumb_tip_3" pos="-0.0242 0.005 0.0104" xyaxes="1 0 0 0 1 0" size="0.001" group="5"/>
        </body>
      </body>
    </body>
  </body>
</mujocoinclude>

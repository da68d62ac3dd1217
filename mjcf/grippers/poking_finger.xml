<mujocoinclude>
  <!-- The poking finger of [E] as a tool on the RX60 (docs/poking.md): a
       cylinder of the free finger's diameter (20 mm) on a short adapter,
       100 mm from the tool mount to its tip, so the F/T sensor (164 mm wide)
       stays 10 cm above the table while the finger pushes a 3 cm prism. The
       TCP is the centre of the tip face, Z along the finger. Its contact
       group is the free finger's (contype/conaffinity 2: it touches only the
       poked object), and its friction is zero so that the contact takes the
       object's finger-contact friction (MuJoCo uses the larger of the two),
       exactly as the free finger's does. Masses are estimates (aluminium). -->
  <body name="poking_finger" pos="0 0 0">
    <geom name="poking_finger_adapter" type="cylinder" size="0.02 0.005" pos="0 0 0.005" material="rx60_dark" contype="0" conaffinity="0" mass="0.03" group="1"/>
    <geom name="poking_finger" type="cylinder" size="0.01 0.045" pos="0 0 0.055" rgba="0.1 0.7 0.2 1" contype="2" conaffinity="2" condim="3" friction="0 0 0" mass="0.085" group="1"/>
    <site name="tcp" pos="0 0 0.100" size="0.004" rgba="1 0 0 1" group="5"/>
  </body>
</mujocoinclude>

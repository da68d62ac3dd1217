<mujocoinclude>
  <asset>
    <!-- The foam's speckle texture as an image, not as MuJoCo's builtin
         (flat, rgb1 0.20 0.22 0.26, mark "random" 0.08 in markrgb 0.28 0.30 0.34,
         512 x 512): the speckles MuJoCo 2.2.2 drew, which the stereo and box
         results were measured on. Since 3.x the builtin draws other speckles
         (another random generator) and a finite plane's texture starts at the
         plane's corner instead of its centre, half a tile away on this floor
         (12 m, 6 repeats); the image is 2.2.2's bitmap turned by half its width
         and height, so the camera sees 2.2.2's floor. MuJoCo 4 finds the file
         next to this one; the PNG has no colour-space chunk, so it is read as
         linear, like the builtin (no colorspace attribute, which 2.2.2's
         mujoco-testxml rejects). -->
    <texture name="foam_tex" type="2d" file="foam.png"/>
    <material name="foam" texture="foam_tex" texrepeat="6 6" specular="0.05" shininess="0.05" reflectance="0"/>
    <texture name="hard_tex" type="2d" builtin="checker" rgb1="0.55 0.55 0.52" rgb2="0.50 0.50 0.47" width="512" height="512"/>
    <material name="hard_floor" texture="hard_tex" texrepeat="8 8" specular="0.2" shininess="0.2" reflectance="0"/>
    <material name="rx60_cream" rgba="0.93 0.91 0.84 1" specular="0.4" shininess="0.4"/>
    <material name="rx60_dark" rgba="0.25 0.25 0.27 1" specular="0.3"/>
    <material name="ft_grey" rgba="0.62 0.64 0.67 1" specular="0.6" shininess="0.6"/>
    <material name="pg70_grey" rgba="0.45 0.47 0.50 1" specular="0.5" shininess="0.5"/>
    <material name="finger_dark" rgba="0.15 0.15 0.16 1" specular="0.3"/>
    <material name="storage_box" rgba="0.70 0.55 0.35 1" specular="0.1"/>
    <material name="pedestal" rgba="0.35 0.36 0.38 1" specular="0.2"/>
  </asset>
</mujocoinclude>

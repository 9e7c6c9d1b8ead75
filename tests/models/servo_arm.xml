<!-- Synthetic test arm (written for armbench's tests, no third-party file) in the style of a
     MuJoCo Menagerie 6-DOF arm: position servos through general gainprm/biasprm in default
     classes (forcerange in the class), childclass, autolimits, implicitfast, a joint
     actuatorfrcrange, body gravcomp, camera resolution, STL and OBJ meshes in a meshdir, and a
     keyframe with ctrl. Three hinges to keep the tests short. -->
<mujoco model="servo_arm">
  <compiler angle="radian" meshdir="assets" autolimits="true"/>
  <option integrator="implicitfast" timestep="0.001"/>
  <default>
    <default class="arm">
      <joint axis="0 1 0" range="-3 3" armature="0.1" damping="0.5"/>
      <geom contype="0" conaffinity="0"/>
      <general gaintype="fixed" biastype="affine" ctrlrange="-3 3" gainprm="500"
               biasprm="0 -500 -50" forcerange="-30 30"/>
      <default class="big">
        <general forcerange="-60 60"/>
      </default>
    </default>
  </default>
  <asset>
    <mesh name="base_mesh" file="link.stl"/>
    <mesh name="tip_mesh" file="cap.obj"/>
  </asset>
  <worldbody>
    <camera name="side" pos="1.5 0 0.5" xyaxes="0 1 0 0 0 1" resolution="640 480"/>
    <body name="base_link" childclass="arm">
      <geom type="mesh" mesh="base_mesh" mass="2"/>
      <body name="link1" pos="0 0 0.1" gravcomp="1">
        <joint name="shoulder_pan" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.04" mass="2"/>
        <body name="link2" pos="0 0 0.2">
          <joint name="shoulder_lift"/>
          <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.035" mass="1.5"/>
          <body name="link3" pos="0.3 0 0">
            <joint name="elbow" actuatorfrcrange="-20 20"/>
            <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.03" mass="0.8"/>
            <geom type="mesh" mesh="tip_mesh" pos="0.25 0 0" mass="0.2"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <general class="big" name="shoulder_pan_act" joint="shoulder_pan"/>
    <general class="big" name="shoulder_lift_act" joint="shoulder_lift"/>
    <general class="arm" name="elbow_act" joint="elbow"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="0 -0.5 1" ctrl="0 -0.5 1"/>
  </keyframe>
</mujoco>

<!-- Synthetic test arm (written for armbench's tests, no third-party file) in the style of a
     MuJoCo Menagerie 7-DOF arm with a parallel gripper: <position> servos with kv, dampratio and
     inheritrange, a hand with two slide-joint fingers coupled by an equality constraint and
     driven through a fixed tendon, finger sensors, a keyframe covering the fingers, and
     collidable finger pads. Four arm hinges to keep the tests short. -->
<mujoco model="gripper_arm">
  <compiler angle="radian" autolimits="true"/>
  <option integrator="implicitfast"/>
  <default>
    <default class="link">
      <joint axis="0 0 1" damping="1" armature="0.05"/>
      <geom contype="0" conaffinity="0"/>
      <position kp="400" kv="40" inheritrange="1" forcerange="-50 50"/>
      <default class="wrist">
        <position kp="100" dampratio="1" forcerange="-12 12"/>
      </default>
    </default>
    <default class="finger">
      <joint type="slide" axis="0 1 0" range="0 0.04" damping="10"/>
      <geom type="box" size="0.01 0.005 0.02" contype="1" conaffinity="1" mass="0.05"/>
    </default>
  </default>
  <worldbody>
    <body name="link1" childclass="link" pos="0 0 0.1">
      <joint name="joint1" range="-2.8 2.8"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.25" size="0.05" mass="3"/>
      <body name="link2" pos="0 0 0.25" quat="0.7071068 0.7071068 0 0">
        <joint name="joint2" range="-1.7 1.7"/>
        <geom type="capsule" fromto="0 0 0 0 -0.3 0" size="0.04" mass="2"/>
        <body name="link3" pos="0 -0.3 0" quat="0.7071068 -0.7071068 0 0">
          <joint name="joint3" range="-2.8 2.8"/>
          <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.035" mass="1.2"/>
          <body name="link4" pos="0.25 0 0" quat="0.7071068 0.7071068 0 0">
            <joint name="joint4" range="-3 0" class="wrist"/>
            <geom type="capsule" fromto="0 0 0 0.1 0 0" size="0.03" mass="0.6"/>
            <body name="hand" pos="0.12 0 0">
              <geom type="box" size="0.02 0.06 0.02" mass="0.6"/>
              <body name="left_finger" pos="0.04 0.02 0" childclass="finger">
                <joint name="finger_joint1"/>
                <geom/>
              </body>
              <body name="right_finger" pos="0.04 -0.02 0" childclass="finger">
                <joint name="finger_joint2" axis="0 -1 0"/>
                <geom/>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <tendon>
    <fixed name="split">
      <joint joint="finger_joint1" coef="0.5"/>
      <joint joint="finger_joint2" coef="0.5"/>
    </fixed>
  </tendon>
  <equality>
    <joint name="mimic" joint1="finger_joint1" joint2="finger_joint2" polycoef="0 1 0 0 0"/>
  </equality>
  <actuator>
    <position class="link" name="actuator1" joint="joint1"/>
    <position class="link" name="actuator2" joint="joint2"/>
    <position class="link" name="actuator3" joint="joint3"/>
    <position class="wrist" name="actuator4" joint="joint4"/>
    <general name="actuator8" tendon="split" forcerange="-100 100" ctrlrange="0 255" biastype="affine"
             gainprm="0.01568627451 0 0" biasprm="0 -100 -10"/>
  </actuator>
  <sensor>
    <jointpos name="finger_pos" joint="finger_joint1"/>
    <jointpos name="joint1_pos" joint="joint1"/>
    <actuatorfrc name="grip_force" actuator="actuator8"/>
  </sensor>
  <keyframe>
    <key name="home" qpos="0 0.3 0 -1.5 0.04 0.04" ctrl="0 0.3 0 -1.5 255"/>
  </keyframe>
</mujoco>

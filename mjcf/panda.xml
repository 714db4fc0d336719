<!--
  Franka Emika Panda with the Franka Hand, written for clutterbench from the public kinematics
  (Craig's modified DH: a_{i-1}, d_i, alpha_{i-1}; see README "Panda model").
  Body i sits at (a, -d sin(alpha), d cos(alpha)) in body i-1, rotated Rx(alpha); every arm joint
  turns about its body's z axis. Collision geometry: capsules along each link's shell and joint
  housings, boxes for the palm and fingers. Robot geoms use contype 2 / conaffinity 0, so the robot
  collides with the table and objects (contype 1, conaffinity 3) but not with itself.
  Control: joint-space position servos with gravity compensation (body gravcomp). The Franka
  Hand moves both fingers with one self-locking spindle: a speed-limited drive with a force
  limit that loads cannot backdrive. Modelled per finger by four actuators:
  - act_finger_*: a velocity servo whose command is the finger speed (at most 0.05 m/s, the
    hand's limit; the execution commands 0.0475) and whose force saturates at 70 N per finger
    (the hand's continuous grasp force). kv = 1465 N s/m: stalled at the 0.0475 m/s command
    it pushes 69.6 N, just under its limit, so it is not saturated while it closes or
    squeezes and MuJoCo's implicit integration of its damping cannot overshoot the command
    when an object slips away (a saturated servo's force is integrated explicitly: 70 N on
    2 kg for one 2 ms step is 0.07 m/s). One servo per finger caps each finger's own speed
    (a servo on the fingers' mean lets one finger run ahead when the other is blocked).
  - lock_finger_*: the spindle's self-locking while the hand holds an opening, a damper
    -1e6 N s/m x finger speed x ctrl (ctrl 1 = locked, 0 = turning): a load on a finger (a
    pad on the table, an object) moves it by at most its force / 1e6 m/s. The execution locks
    it once the fingers are at their opening, and while squeezing once both fingers have
    stalled on an object for 10 ms (a jolt of the object cannot kick a finger: a one-sided
    stop that is not pushing at a step's start is integrated explicitly for that step) until
    the locks, not the object, take a quarter of the drive's force (the object slipped: the
    motor closes on).
  - open_stop_finger_* and close_stop_finger_*: the speed band the spindle lets a finger
    move in, as two one-sided velocity servos of 2e4 N s/m whose commands are the band's
    edges: one pushes back only when the finger opens faster than the upper edge,
    the other only when it closes faster than the lower. Squeezing, the band is [-0.05, 0]:
    the motor closes the finger, an object jammed against the pads cannot push it open, and
    a load cannot drag it closed faster than the hand's speed. Otherwise the band is
    [-0.05, 0.05].
  The lock's and the stops' force limits (1e5 N) are never reached: a saturated damper is
  integrated explicitly, and 1000 N on 2 kg for one 2 ms step is 1 m/s (with a 1000 N limit
  the stops of a finger jolted by an object rang at +-0.75 m/s).
  The fingers are coupled by an equality (the spindle moves both). The execution closes a
  position loop around the servos (command = gain x error, capped at the speed limit).
  Reflected inertia of the spindle: armature 2 kg per finger (with a bare 15 g finger
  MuJoCo's soft contacts and joint limits give way under 70 N).
  Finger pads: priority 1, so their own friction, solref and solimp apply to every contact
  (MuJoCo otherwise takes the larger friction and mixes solref); sliding 1.0 (elastomer pad on
  wood, cardboard, plastic), torsional 0.005 m = (2/3) mu a for a uniformly loaded contact patch
  of radius a = 7.5 mm (Johnson, Contact Mechanics, 1985), rolling 0.0001 (unused at condim 4).
-->
<mujoco model="panda">
  <compiler angle="radian" autolimits="true"/>
  <default>
    <default class="panda">
      <joint armature="0.1" damping="1"/>
      <geom type="capsule" contype="2" conaffinity="0" group="1" rgba="0.93 0.93 0.95 1" density="0"/>
      <default class="finger">
        <joint type="slide" range="0 0.04" armature="2" damping="10"/>
        <geom type="box" condim="4" priority="1" friction="1.0 0.005 0.0001" rgba="0.2 0.2 0.22 1"
              solref="0.004 1" solimp="0.95 0.99 0.001"/>
      </default>
    </default>
  </default>

  <worldbody>
    <body name="panda_link0" childclass="panda" pos="0 0 0">
      <inertial pos="-0.04 0 0.06" mass="3.06" diaginertia="0.009 0.012 0.012"/>
      <geom name="link0_shell" fromto="-0.05 0 0.03 0 0 0.14" size="0.075"/>
      <body name="panda_link1" pos="0 0 0.333" gravcomp="1">
        <inertial pos="0 -0.03 -0.12" mass="4.97" diaginertia="0.070 0.067 0.009"/>
        <joint name="joint1" range="-2.8973 2.8973"/>
        <geom name="link1_shell" fromto="0 0 -0.19 0 0 -0.03" size="0.065"/>
        <geom name="link1_housing" fromto="0 -0.055 0 0 0.055 0" size="0.062"/>
        <body name="panda_link2" quat="0.70710678 -0.70710678 0 0" gravcomp="1">
          <inertial pos="0 -0.07 0.03" mass="0.65" diaginertia="0.008 0.003 0.008"/>
          <joint name="joint2" range="-1.7628 1.7628"/>
          <geom name="link2_housing" fromto="0 0 -0.055 0 0 0.055" size="0.062"/>
          <geom name="link2_shell" fromto="0 0 0 0 -0.2 0" size="0.062"/>
          <body name="panda_link3" pos="0 -0.316 0" quat="0.70710678 0.70710678 0 0" gravcomp="1">
            <inertial pos="0.04 0.02 -0.07" mass="3.23" diaginertia="0.037 0.036 0.011"/>
            <joint name="joint3" range="-2.8973 2.8973"/>
            <geom name="link3_shell" fromto="0 0 -0.14 0 0 -0.03" size="0.062"/>
            <geom name="link3_elbow" fromto="0 0 0 0.0825 0 0" size="0.058"/>
            <body name="panda_link4" pos="0.0825 0 0" quat="0.70710678 0.70710678 0 0" gravcomp="1">
              <inertial pos="-0.05 0.05 0.03" mass="3.59" diaginertia="0.026 0.026 0.011"/>
              <joint name="joint4" range="-3.0718 -0.0698"/>
              <geom name="link4_housing" fromto="0 0 -0.055 0 0 0.055" size="0.058"/>
              <geom name="link4_shell" fromto="0 0 0 -0.0825 0.1 0" size="0.058"/>
              <body name="panda_link5" pos="-0.0825 0.384 0" quat="0.70710678 -0.70710678 0 0" gravcomp="1">
                <inertial pos="0 0.04 -0.11" mass="1.23" diaginertia="0.036 0.032 0.005"/>
                <joint name="joint5" range="-2.8973 2.8973"/>
                <geom name="link5_shell" fromto="0 0 -0.27 0 0 -0.1" size="0.056"/>
                <geom name="link5_wrist" fromto="0 0.075 -0.11 0 0.075 -0.02" size="0.035"/>
                <body name="panda_link6" quat="0.70710678 0.70710678 0 0" gravcomp="1">
                  <inertial pos="0.06 -0.01 0.01" mass="1.67" diaginertia="0.002 0.004 0.005"/>
                  <joint name="joint6" range="-0.0175 3.7525"/>
                  <geom name="link6_housing" fromto="0 0 -0.04 0 0 0.02" size="0.055"/>
                  <geom name="link6_shell" fromto="0 0 0 0.088 0 0" size="0.048"/>
                  <body name="panda_link7" pos="0.088 0 0" quat="0.70710678 0.70710678 0 0" gravcomp="1">
                    <inertial pos="0 0 0.08" mass="0.74" diaginertia="0.001 0.001 0.001"/>
                    <joint name="joint7" range="-2.8973 2.8973"/>
                    <geom name="link7_shell" fromto="0 0 -0.01 0 0 0.085" size="0.045"/>
                    <!-- Franka Hand: on the flange (d = 0.107), turned -45 deg about the flange z. -->
                    <body name="panda_hand" pos="0 0 0.107" quat="0.92387953 0 0 -0.38268343" gravcomp="1">
                      <inertial pos="0 0 0.03" mass="0.73" diaginertia="0.0025 0.0005 0.0024"/>
                      <geom name="hand_mount" type="cylinder" pos="0 0 0.006" size="0.035 0.006"/>
                      <geom name="hand_palm" type="box" pos="0 0 0.0332" size="0.025 0.1 0.0252"/>
                      <site name="tcp" pos="0 0 0.1034" size="0.005" rgba="1 0 0 1" group="3"/>
                      <body name="left_finger" pos="0 0 0.0584" gravcomp="1">
                        <inertial pos="0 0.01 0.027" mass="0.015" diaginertia="2.4e-6 2.4e-6 4e-7"/>
                        <joint name="finger_left" class="finger" axis="0 1 0"/>
                        <geom name="left_finger_pad" class="finger" pos="0 0.006 0.027" size="0.0105 0.006 0.027"/>
                      </body>
                      <body name="right_finger" pos="0 0 0.0584" gravcomp="1">
                        <inertial pos="0 -0.01 0.027" mass="0.015" diaginertia="2.4e-6 2.4e-6 4e-7"/>
                        <joint name="finger_right" class="finger" axis="0 -1 0"/>
                        <geom name="right_finger_pad" class="finger" pos="0 -0.006 0.027" size="0.0105 0.006 0.027"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint joint1="finger_left" joint2="finger_right" solref="0.005 1" solimp="0.95 0.99 0.001"/>
  </equality>

  <actuator>
    <position name="act_joint1" joint="joint1" kp="3000" kv="300" forcerange="-87 87" ctrlrange="-2.8973 2.8973"/>
    <position name="act_joint2" joint="joint2" kp="3000" kv="300" forcerange="-87 87" ctrlrange="-1.7628 1.7628"/>
    <position name="act_joint3" joint="joint3" kp="3000" kv="300" forcerange="-87 87" ctrlrange="-2.8973 2.8973"/>
    <position name="act_joint4" joint="joint4" kp="3000" kv="300" forcerange="-87 87" ctrlrange="-3.0718 -0.0698"/>
    <position name="act_joint5" joint="joint5" kp="1000" kv="100" forcerange="-12 12" ctrlrange="-2.8973 2.8973"/>
    <position name="act_joint6" joint="joint6" kp="1000" kv="100" forcerange="-12 12" ctrlrange="-0.0175 3.7525"/>
    <position name="act_joint7" joint="joint7" kp="1000" kv="100" forcerange="-12 12" ctrlrange="-2.8973 2.8973"/>
    <!-- Command: the finger's speed, m/s (negative closes). -->
    <velocity name="act_finger_left" joint="finger_left" kv="1465" forcerange="-70 70" ctrlrange="-0.05 0.05"/>
    <velocity name="act_finger_right" joint="finger_right" kv="1465" forcerange="-70 70" ctrlrange="-0.05 0.05"/>
    <!-- Command: 1 = spindle locked, 0 = turning. Force = -1e6 x ctrl x finger speed. -->
    <general name="lock_finger_left" joint="finger_left" gaintype="affine" gainprm="0 0 -1e6" forcerange="-1e5 1e5" ctrlrange="0 1"/>
    <general name="lock_finger_right" joint="finger_right" gaintype="affine" gainprm="0 0 -1e6" forcerange="-1e5 1e5" ctrlrange="0 1"/>
    <!-- The speed band the spindle lets each finger move in: stops that act only outside it
         (one-sided velocity servos, command = the band's edge, m/s). -->
    <velocity name="open_stop_finger_left" joint="finger_left" kv="2e4" forcerange="-1e5 0" ctrlrange="-0.05 0.05"/>
    <velocity name="open_stop_finger_right" joint="finger_right" kv="2e4" forcerange="-1e5 0" ctrlrange="-0.05 0.05"/>
    <velocity name="close_stop_finger_left" joint="finger_left" kv="2e4" forcerange="0 1e5" ctrlrange="-0.05 0.05"/>
    <velocity name="close_stop_finger_right" joint="finger_right" kv="2e4" forcerange="0 1e5" ctrlrange="-0.05 0.05"/>
  </actuator>

  <keyframe>
    <key name="ready" qpos="0 -0.78539816 0 -2.35619449 0 1.57079633 0.78539816 0.04 0.04"
         ctrl="0 -0.78539816 0 -2.35619449 0 1.57079633 0.78539816 0 0 1 1 0.05 0.05 -0.05 -0.05"/>
  </keyframe>
</mujoco>

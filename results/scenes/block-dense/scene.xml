<mujoco model="clutterbench_scene">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" integrator="implicitfast" cone="elliptic" impratio="10" iterations="50" ls_iterations="20"/>
  <size memory="64M"/>
  <visual>
    <global offwidth="1280" offheight="960"/>
  </visual>
  <default>
    <default class="panda">
      <joint armature="0.1" damping="1"/>
      <geom type="capsule" contype="2" conaffinity="0" group="1" rgba="0.93 0.93 0.95 1" density="0"/>
      <default class="finger">
        <joint type="slide" range="0 0.04" armature="2" damping="350"/>
        <geom type="box" condim="4" priority="1" friction="1.0 0.005 0.0001" rgba="0.2 0.2 0.22 1"
              solref="0.004 1" solimp="0.95 0.99 0.001"/>
      </default>
    </default>
  </default>
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.35 0.37 0.4" rgb2="0.3 0.32 0.35" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
    <mesh name="blocks_arch_c2" vertex="-0.015 -0.015 -0.0175 -0.013858 -0.015 0.0175 -0.015 -0.015 0.0175 -0.013858 0.015 0.0175 -0.015 0.015 0.0175 -0.013858 -0.015 -0.01176 -0.015 0.015 -0.0175 -0.013858 0.015 -0.01176" face="0 1 2 3 2 1 0 2 4 2 3 4 3 1 5 1 0 5 0 4 6 4 3 6 5 0 6 3 5 7 5 6 7 6 3 7"/>
    <mesh name="blocks_arch_c3" vertex="-0.013858 -0.015 -0.01176 -0.010607 -0.015 0.0175 -0.013858 -0.015 0.0175 -0.010607 0.015 0.0175 -0.013858 0.015 0.0175 -0.013858 0.015 -0.01176 -0.010607 -0.015 -0.006893 -0.010607 0.015 -0.006893" face="0 1 2 3 2 1 0 2 4 2 3 4 0 4 5 4 3 5 0 5 6 3 1 6 1 0 6 5 3 7 3 6 7 6 5 7"/>
    <mesh name="blocks_arch_c4" vertex="-0.010607 -0.015 -0.006893 -0.00574 -0.015 0.0175 -0.010607 -0.015 0.0175 -0.00574 0.015 0.0175 -0.010607 0.015 0.0175 -0.010607 0.015 -0.006893 -0.00574 -0.015 -0.003642 -0.00574 0.015 -0.003642" face="0 1 2 3 2 1 0 2 4 2 3 4 0 4 5 4 3 5 0 5 6 3 1 6 1 0 6 5 3 7 3 6 7 6 5 7"/>
    <mesh name="blocks_arch_c5" vertex="-0.00574 -0.015 -0.003642 0 -0.015 0.0175 -0.00574 -0.015 0.0175 0 0.015 0.0175 -0.00574 0.015 0.0175 -0.00574 0.015 -0.003642 0 -0.015 -0.0025 0 0.015 -0.0025" face="0 1 2 3 2 1 0 2 4 2 3 4 0 4 5 4 3 5 0 5 6 3 1 6 1 0 6 5 3 7 3 6 7 6 5 7"/>
    <mesh name="blocks_arch_c6" vertex="0 0.015 0.0175 0 -0.015 0.0175 0.00574 -0.015 0.0175 0.00574 -0.015 -0.003642 0.00574 0.015 0.0175 0.00574 0.015 -0.003642 0 -0.015 -0.0025 0 0.015 -0.0025" face="0 1 2 3 2 1 0 2 4 2 3 4 4 3 5 0 4 5 5 3 6 1 0 6 3 1 6 5 6 7 0 5 7 6 0 7"/>
    <mesh name="blocks_arch_c7" vertex="0.010607 -0.015 -0.006893 0.010607 0.015 -0.006893 0.010607 -0.015 0.0175 0.00574 0.015 0.0175 0.010607 0.015 0.0175 0.00574 -0.015 -0.003642 0.00574 -0.015 0.0175 0.00574 0.015 -0.003642" face="0 1 2 1 3 4 3 2 4 2 1 4 1 0 5 0 2 5 3 5 6 5 2 6 2 3 6 1 5 7 3 1 7 5 3 7"/>
    <mesh name="blocks_arch_c8" vertex="0.013858 -0.015 -0.01176 0.013858 0.015 -0.01176 0.013858 -0.015 0.0175 0.010607 0.015 0.0175 0.013858 0.015 0.0175 0.010607 -0.015 -0.006893 0.010607 -0.015 0.0175 0.010607 0.015 -0.006893" face="0 1 2 1 3 4 3 2 4 2 1 4 1 0 5 0 2 5 3 5 6 5 2 6 2 3 6 1 5 7 3 1 7 5 3 7"/>
    <mesh name="blocks_arch_c9" vertex="0.015 -0.015 -0.0175 0.015 0.015 -0.0175 0.015 -0.015 0.0175 0.013858 0.015 0.0175 0.015 0.015 0.0175 0.013858 -0.015 -0.01176 0.013858 -0.015 0.0175 0.013858 0.015 -0.01176" face="0 1 2 1 3 4 3 2 4 2 1 4 1 0 5 0 2 5 3 5 6 5 2 6 2 3 6 1 5 7 3 1 7 5 3 7"/>
    <mesh name="blocks_half_cylinder_c0" vertex="-0.025 0.015 -0.0125 0.013889 0.015 0.008287 0.025 0.015 -0.0125 0.025 -0.015 -0.0125 0.02452 0.015 -0.007623 0.023097 0.015 -0.002933 0.020787 0.015 0.001389 0.017678 0.015 0.005178 0.009567 0.015 0.010597 0.004877 0.015 0.01202 0 0.015 0.0125 -0.004877 0.015 0.01202 -0.009567 0.015 0.010597 -0.009567 -0.015 0.010597 -0.013889 0.015 0.008287 -0.017678 0.015 0.005178 -0.020787 0.015 0.001389 -0.023097 0.015 -0.002933 -0.02452 0.015 -0.007623 0.02452 -0.015 -0.007623 0.023097 -0.015 -0.002933 0.020787 -0.015 0.001389 0.017678 -0.015 0.005178 0.013889 -0.015 0.008287 0.009567 -0.015 0.010597 0.004877 -0.015 0.01202 0 -0.015 0.0125 -0.004877 -0.015 0.01202 -0.013889 -0.015 0.008287 -0.017678 -0.015 0.005178 -0.020787 -0.015 0.001389 -0.023097 -0.015 -0.002933 -0.02452 -0.015 -0.007623 -0.025 -0.015 -0.0125" face="0 1 2 3 0 2 2 1 4 3 2 4 4 1 5 5 1 6 6 1 7 1 0 8 8 0 9 9 0 10 10 0 11 11 0 12 13 11 12 12 0 14 13 12 14 14 0 15 15 0 16 16 0 17 17 0 18 4 5 19 3 4 19 13 3 19 5 6 20 19 5 20 13 19 20 6 7 21 20 6 21 13 20 21 7 1 22 21 7 22 13 21 22 1 8 23 22 1 23 13 22 23 8 9 24 23 8 24 13 23 24 9 10 25 24 9 25 13 24 25 10 11 26 25 10 26 13 25 26 11 13 27 26 11 27 13 26 27 14 15 28 3 13 28 13 14 28 15 16 29 3 28 29 28 15 29 16 17 30 3 29 30 29 16 30 17 18 31 3 30 31 30 17 31 18 0 32 3 31 32 31 18 32 0 3 33 3 32 33 32 0 33"/>
    <mesh name="blocks_hexagonal_prism_c0" vertex="0.025 0 0.02 -0.0125 0.021651 0.02 -0.0125 -0.021651 0.02 0.025 0 -0.02 -0.025 0 -0.02 0.0125 0.021651 -0.02 -0.0125 0.021651 -0.02 -0.0125 -0.021651 -0.02 0.0125 -0.021651 -0.02 0.0125 0.021651 0.02 -0.025 0 0.02 0.0125 -0.021651 0.02" face="0 1 2 3 4 5 0 3 5 5 4 6 4 1 6 1 5 6 4 3 7 2 4 7 3 0 8 7 3 8 2 7 8 5 1 9 0 5 9 1 0 9 4 2 10 1 4 10 2 1 10 8 0 11 0 2 11 2 8 11"/>
    <mesh name="blocks_triangular_prism_c0" vertex="-0.025 0.015 -0.02 0 -0.015 0.02 0 0.015 0.02 0.025 -0.015 -0.02 0.025 0.015 -0.02 -0.025 -0.015 -0.02" face="0 1 2 3 2 1 0 2 4 2 3 4 3 0 4 0 3 5 3 1 5 1 0 5"/>
  </asset>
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
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.1" material="floor_mat" contype="1" conaffinity="3"/>
    <geom name="table" type="plane" pos="0.45 0 0" size="0.55 0.6 0.01" rgba="0.62 0.55 0.46 1"
          friction="0.6 0.005 0.0005" condim="6" contype="1" conaffinity="3"/>
    <light name="key" pos="0.5 -0.6 1.6" dir="0 0.35 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="1.2 0.8 1.2" dir="-0.5 -0.5 -1" diffuse="0.35 0.35 0.35" castshadow="false"/>
    <camera name="depth_cam" mode="targetbody" target="workspace_centre" pos="1.05 0.0 0.62" fovy="42.5"/>
    <body name="workspace_centre" pos="0.5 0 0.0"/>
    <body name="obj0" pos="0.5802371970757452 0.002169574205100687 0.01748129142691971" quat="0.00016600767655721726 0.992565876014356 -0.12170739651663441 -0.0005136598565719789">
      <freejoint name="obj0_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj0_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj0_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj1" pos="0.600730027436213 0.09572958167018868 0.01986753088664558" quat="0.7527481847325406 -0.000978409522240121 0.0001924069514775895 -0.6583078125590162">
      <freejoint name="obj1_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj1_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj2" pos="0.5687928445778657 0.11891254473913809 0.014898083317499948" quat="0.335653357780843 0.3352034348754159 0.622612653228662 0.6223575858762661">
      <freejoint name="obj2_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj2_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj3" pos="0.4616902557661575 0.10755420833193705 0.014893274160568902" quat="0.6858469041270485 -0.6859757400213905 0.17184576380167282 -0.17181484704433553">
      <freejoint name="obj3_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj3_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj4" pos="0.4256030498108943 -0.1333017368531065 0.019756376324661134" quat="0.061289429132741366 -0.16533832972685217 -0.6871712276880735 0.7047712724262983">
      <freejoint name="obj4_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj4_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj5" pos="0.5396364320717807 -0.12162219413517608 0.01049101472106623" quat="0.3784288389911078 -0.5465234024141222 -0.6829271112653581 -0.3028437635684229">
      <freejoint name="obj5_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj5_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj6" pos="0.6357790328114172 -0.054752956474369695 0.019792765221131752" quat="0.09961473591075448 -0.7066820479644931 -0.024504756910471673 0.7000549295326042">
      <freejoint name="obj6_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj6_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj7" pos="0.5134004945353503 0.15549796756937329 0.014857846667167168" quat="0.2626516995842072 0.2626516995491055 0.6565166294222593 0.6565166294325907">
      <freejoint name="obj7_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj7_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj8" pos="0.6367375998088166 -0.09644935847700994 0.012392244138986987" quat="0.9887496370729104 0.00000000003625264569357742 0.000000000005504731914001018 0.1495799290954109">
      <freejoint name="obj8_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj8_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj9" pos="0.6323870210260902 0.14474354960879476 0.01240859711478218" quat="0.00002386967669671319 -0.87783379836125 -0.4789652571048993 0.00032306552979616385">
      <freejoint name="obj9_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj9_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj10" pos="0.4795063062721704 -0.11385299549840903 0.019892244579783825" quat="0.652817591589126 0.2717152776121393 -0.6528175916285842 0.27171527760541214">
      <freejoint name="obj10_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj10_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj11" pos="0.5358391929944558 -0.018026285137437273 0.017447047844848466" quat="0.9919876303854209 -0.00026310526093408746 0.00013006014975974073 -0.12633469445206527">
      <freejoint name="obj11_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj11_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj11_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj12" pos="0.5785066784176316 0.1645891484327489 0.014892244579783814" quat="0.405952060087797 0.40595206011493373 -0.5789671190334905 -0.5789671189946582">
      <freejoint name="obj12_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj12_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj13" pos="0.4212065309994599 -0.01898036946509714 0.019709535510791798" quat="0.6476452214291368 -0.6595651186653418 -0.25369831752721433 -0.2848976747603225">
      <freejoint name="obj13_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj13_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj14" pos="0.38967235196471517 0.03378972832225064 0.02151755779488246" quat="0.6469554619845915 0.6458957448652654 -0.2868548583944956 -0.2863243042228897">
      <freejoint name="obj14_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj14_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj15" pos="0.5817455093751098 -0.039776713675356776 0.01664785583172099" quat="0.24494771365370016 -0.738064259435798 -0.5262145374660043 -0.3440349213070543">
      <freejoint name="obj15_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj15_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj16" pos="0.4426162165266574 0.07588847053451135 0.01987637551527071" quat="0.06630940298561289 -0.00040873268676763454 0.00029047389096389806 0.9977989835824655">
      <freejoint name="obj16_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj16_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj17" pos="0.5063822405677428 -0.07159802420370198 0.01748907136275946" quat="0.000000000005135984390059528 -0.6075939564808288 -0.7942478102254816 0.000000000013646555123810841">
      <freejoint name="obj17_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj17_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj17_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj18" pos="0.3829433046538059 -0.11536120028830105 0.02761419350914413" quat="0.3041353923751432 -0.18491926923015478 0.9327400611888492 0.057467427518771104">
      <freejoint name="obj18_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj18_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj19" pos="0.3915468377275283 0.08910749912069851 0.024857847002233896" quat="0.4717439835868656 0.0000000009755023730931536 -0.0000000036047895491387062 0.8817355691756997">
      <freejoint name="obj19_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj19_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj20" pos="0.48007969130535216 -0.01760287755798771 0.01988699160054661" quat="0.05171776776357642 0.7050839626999007 0.05135718347051453 -0.7053682143015333">
      <freejoint name="obj20_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj20_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj21" pos="0.510937349144043 0.04992059817794467 0.019892244579783832" quat="0.5551261565472733 0.5551261565720663 -0.43798966916044124 -0.43798966918787635">
      <freejoint name="obj21_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj21_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj22" pos="0.4768103819723912 0.02918959972911963 0.03134370936315402" quat="0.5816574569895226 -0.46861886123076024 -0.5303033049694443 -0.40106030764182043">
      <freejoint name="obj22_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj22_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj22_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj23" pos="0.45967733681072204 -0.052783765870398944 0.024357179881462965" quat="0.3306602511058012 -0.63274882346325 -0.3424578403171103 -0.6107498279572923">
      <freejoint name="obj23_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj23_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj24" pos="0.5817349290122276 0.0007865681775300308 0.0501229111741229" quat="0.0757431372736078 0.9070005091281446 -0.05362649882612689 0.41077640173321717">
      <freejoint name="obj24_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj24_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj25" pos="0.5836915121208426 -0.09115179203261016 0.02349111374941562" quat="0.3737084353629536 0.30719937895113936 -0.5521432043329926 -0.6790496512181584">
      <freejoint name="obj25_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj25_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj26" pos="0.5655284655014727 0.04398915078101403 0.030514955448226477" quat="0.40328860512138387 0.4878631048202685 -0.2696002035127034 0.7257159376782937">
      <freejoint name="obj26_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj26_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj27" pos="0.542101617093351 0.09342543260855762 0.01988079146397559" quat="0.3588386064022575 -0.00009608855376459389 -0.00004502587091995866 0.9333996160782083">
      <freejoint name="obj27_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj27_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj28" pos="0.4384434458484893 0.024690267354086085 0.045121811191400386" quat="0.34669726609322393 -0.0795024515419824 0.4054944734946463 -0.8420537974782838">
      <freejoint name="obj28_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj28_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj29" pos="0.2738674179696806 -0.15181244065699143 0.012392244138987011" quat="0.9983026910296963 0.000000000030894960541853724 0.000000000007235588847372142 0.058238621917648205">
      <freejoint name="obj29_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj29_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj30" pos="0.43256036699577366 -0.08551794125034323 0.024857847001323007" quat="0.000000006365335150599759 0.8333185855781763 0.552793030826174 0.000000017892252710096">
      <freejoint name="obj30_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj30_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj31" pos="0.6155643877067436 0.05451007152189425 0.014857846667201653" quat="0.6945003268985916 -0.6945003268674621 0.1329259040307767 -0.13292590400797885">
      <freejoint name="obj31_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj31_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj32" pos="0.35199124015670025 -0.08836053071549403 0.014988763318644177" quat="0.6974450035401449 0.6973880826457417 0.11665784925525818 0.11666737087858248">
      <freejoint name="obj32_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj32_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj32_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj33" pos="0.549746767068079 -0.28934556719804005 0.012392244579746386" quat="0.9196932124820425 -0.000000000009049439190949975 -0.000000000013789393729252758 -0.3926377400536793">
      <freejoint name="obj33_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj33_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj34" pos="0.23684550281796318 0.038392470602233345 0.021543244343885617" quat="0.14008296895824837 0.14008296848066526 -0.6930921742037038 -0.6930921741060637">
      <freejoint name="obj34_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj34_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
  </worldbody>
  <tendon>
    <fixed name="finger_split">
      <joint joint="finger_left" coef="0.5"/>
      <joint joint="finger_right" coef="0.5"/>
    </fixed>
  </tendon>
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
    <position name="act_fingers" tendon="finger_split" kp="30000" forcerange="-140 140" ctrlrange="-0.05 0.04"/>
  </actuator>
  <keyframe>
    <key name="settled" qpos="0.0000000000000000043491529869512805 -0.7853981633974483 -0.0000000000000000024453168357648323 -2.356194490192345 0.00000000000000003966742543784298 1.5707963267948966 0.7853981633974483 0.039999999999893336 0.040000000000106666 0.5802371970757452 0.002169574205100687 0.01748129142691971 0.00016600767655721718 0.9925658760143555 -0.12170739651663436 -0.0005136598565719787 0.600730027436213 0.09572958167018868 0.01986753088664558 0.7527481847325408 -0.0009784095222401211 0.00019240695147758956 -0.6583078125590163 0.5687928445778657 0.11891254473913809 0.014898083317499948 0.33565335778084293 0.3352034348754158 0.6226126532286619 0.622357585876266 0.4616902557661575 0.10755420833193705 0.014893274160568902 0.685846904127048 -0.68597574002139 0.17184576380167269 -0.1718148470443354 0.4256030498108943 -0.1333017368531065 0.019756376324661134 0.061289429132741366 -0.16533832972685217 -0.6871712276880735 0.7047712724262983 0.5396364320717807 -0.12162219413517608 0.01049101472106623 0.37842883899110796 -0.5465234024141225 -0.6829271112653584 -0.302843763568423 0.6357790328114172 -0.054752956474369695 0.019792765221131752 -0.09961473591075437 0.7066820479644923 0.024504756910471645 -0.7000549295326034 0.5134004945353503 0.15549796756937329 0.014857846667167168 0.26265169958420725 0.26265169954910556 0.6565166294222594 0.6565166294325908 0.6367375998088166 -0.09644935847700994 0.012392244138986987 0.9887496370729095 0.000000000036252645693577385 0.000000000005504731914001013 0.14957992909541076 0.6323870210260902 0.14474354960879476 0.01240859711478218 0.0000238696766967132 -0.8778337983612504 -0.4789652571048995 0.000323065529796164 0.4795063062721704 -0.11385299549840903 0.019892244579783825 -0.6528175915891261 -0.27171527761213937 0.6528175916285843 -0.2717152776054122 0.5358391929944558 -0.018026285137437273 0.017447047844848466 0.9919876303854211 -0.0002631052609340875 0.00013006014975974075 -0.1263346944520653 0.5785066784176316 0.1645891484327489 0.014892244579783814 0.40595206008779683 0.40595206011493357 -0.5789671190334903 -0.578967118994658 0.4212065309994599 -0.01898036946509714 0.019709535510791798 0.6476452214291368 -0.6595651186653418 -0.25369831752721433 -0.2848976747603225 0.38967235196471517 0.03378972832225064 0.02151755779488246 0.6469554619845916 0.6458957448652655 -0.28685485839449565 -0.28632430422288974 0.5817455093751098 -0.039776713675356776 0.01664785583172099 0.24494771365370016 -0.738064259435798 -0.5262145374660043 -0.3440349213070543 0.4426162165266574 0.07588847053451135 0.01987637551527071 0.06630940298561289 -0.00040873268676763454 0.00029047389096389806 0.9977989835824655 0.5063822405677428 -0.07159802420370198 0.01748907136275946 0.000000000005135984390059525 -0.6075939564808284 -0.7942478102254811 0.000000000013646555123810831 0.3829433046538059 -0.11536120028830105 0.02761419350914413 0.3041353923751432 -0.18491926923015478 0.9327400611888492 0.057467427518771104 0.3915468377275283 0.08910749912069851 0.024857847002233896 0.4717439835868655 0.0000000009755023730931534 -0.0000000036047895491387054 0.8817355691756995 0.48007969130535216 -0.01760287755798771 0.01988699160054661 -0.051717767763576415 -0.7050839626999006 -0.051357183470514524 0.7053682143015332 0.510937349144043 0.04992059817794467 0.019892244579783832 0.555126156547273 0.5551261565720661 -0.437989669160441 -0.43798966918787613 0.4768103819723912 0.02918959972911963 0.03134370936315402 0.5816574569895224 -0.46861886123076 -0.5303033049694441 -0.40106030764182027 0.45967733681072204 -0.052783765870398944 0.024357179881462965 -0.3306602511058012 0.63274882346325 0.3424578403171103 0.6107498279572923 0.5817349290122276 0.0007865681775300308 0.0501229111741229 0.07574313727360786 0.9070005091281451 -0.053626498826126925 0.41077640173321744 0.5836915121208426 -0.09115179203261016 0.02349111374941562 0.3737084353629536 0.30719937895113936 -0.5521432043329926 -0.6790496512181584 0.5655284655014727 0.04398915078101403 0.030514955448226477 0.40328860512138387 0.4878631048202685 -0.2696002035127034 0.7257159376782937 0.542101617093351 0.09342543260855762 0.01988079146397559 0.3588386064022573 -0.00009608855376459384 -0.00004502587091995863 0.9333996160782078 0.4384434458484893 0.024690267354086085 0.045121811191400386 0.34669726609322365 -0.07950245154198235 0.40549447349464596 -0.8420537974782831 0.2738674179696806 -0.15181244065699143 0.012392244138987011 -0.9983026910296955 -0.0000000000308949605418537 -0.0000000000072355888473721365 -0.058238621917648156 0.43256036699577366 -0.08551794125034323 0.024857847001323007 0.000000006365335150599756 0.8333185855781758 0.5527930308261737 0.00000001789225271009599 0.6155643877067436 0.05451007152189425 0.014857846667201653 0.6945003268985916 -0.6945003268674621 0.1329259040307767 -0.13292590400797885 0.35199124015670025 -0.08836053071549403 0.014988763318644177 0.6974450035401447 0.6973880826457415 0.11665784925525814 0.11666737087858244 0.549746767068079 -0.28934556719804005 0.012392244579746386 -0.9196932124820424 0.000000000009049439190949973 0.000000000013789393729252757 0.39263774005367924 0.23684550281796318 0.038392470602233345 0.021543244343885617 -0.14008296895824834 -0.14008296848066523 0.6930921742037037 0.6930921741060636" ctrl="0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483 0.04"/>
  </keyframe>
</mujoco>

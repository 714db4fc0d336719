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
    <body name="obj0" pos="0.4253372553561917 0.0790864565739955 0.019782517989974907" quat="0.375642138423156 -0.7018345025187025 0.08531955777121775 -0.5992010413683607">
      <freejoint name="obj0_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj0_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj1" pos="0.4778360249051376 0.09485506457033702 0.013178373828974315" quat="0.0035903885780493015 0.9815877777945036 0.025825530238165324 -0.18922363906823225">
      <freejoint name="obj1_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj1_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj2" pos="0.3490561582755852 0.07831092012212269 0.01748907136275956" quat="0.000000000016710958234460005 0.8456967161188726 0.5336638121006099 0.000000000010568147144563737">
      <freejoint name="obj2_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj2_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj2_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj3" pos="0.5802419972429453 -0.06851073928423672 0.01988115794084609" quat="0.000015265503363707345 0.9971190953762492 -0.07585164955234605 -0.00019147637730920566">
      <freejoint name="obj3_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj3_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj4" pos="0.39468760147737575 -0.06694328915673688 0.019892244579783842" quat="0.5531051378620688 0.44053910892718423 0.5531051378390748 -0.44053910890208453">
      <freejoint name="obj4_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj4_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj5" pos="0.4454204363453132 0.12768067950318757 0.019900681825556234" quat="0.336753601433124 0.336436566538326 -0.6223236612250789 -0.6213861193309168">
      <freejoint name="obj5_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj5_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj6" pos="0.3348463430764306 -0.005428046292204872 0.014892244579783859" quat="0.43605270464393764 0.4360527046119129 0.5566489367310083 0.5566489367721641">
      <freejoint name="obj6_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj6_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj7" pos="0.5123208796112863 0.048396985059461335 0.013178895683499007" quat="0.1867400703373706 0.07778066160679878 0.9792250492851331 -0.014022042038563505">
      <freejoint name="obj7_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj7_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj8" pos="0.49368520352546963 -0.12042605582235051 0.01485784666722833" quat="0.657080393666125 -0.657080393628786 -0.2612381218123595 0.26123812179726114">
      <freejoint name="obj8_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj8_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj9" pos="0.5038507556120008 -0.09320087214021518 0.01489224457978382" quat="0.6987857390533765 0.6987857391057555 -0.10815956203636053 -0.10815956202829276">
      <freejoint name="obj9_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj9_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj10" pos="0.55294256754474 0.07309442251744139 0.019787003636022454" quat="0.3012764642646994 -0.37386100383454973 0.6001547447639607 0.6397458278326551">
      <freejoint name="obj10_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj10_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj11" pos="0.5957334854428309 0.08274022055462955 0.01748907789957066" quat="0.000018525554207975715 0.6320875478442398 -0.7748969811586643 -0.000010404252726139211">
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
    <body name="obj12" pos="0.5340372315872663 0.14383545402728332 0.021542971086070662" quat="0.37951767950070725 -0.7064546040461921 0.030362681402304213 0.5966291402088895">
      <freejoint name="obj12_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj12_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj13" pos="0.6368883022891029 -0.026510082740184692 0.019892244304653087" quat="0.8314675632566166 -0.000000000016473063929105087 0.000000000025874253491481112 0.5555732996213049">
      <freejoint name="obj13_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj13_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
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
    <key name="settled" qpos="-0.000000000000000003991135953709634 -0.7853981633974483 0.0000000000000000024632407770726145 -2.356194490192345 -0.00000000000000003734683442136602 1.5707963267948966 0.7853981633974483 0.040000000000102044 0.03999999999989796 0.4253372553561917 0.0790864565739955 0.019782517989974907 0.3756421384231557 -0.7018345025187018 0.08531955777121768 -0.5992010413683602 0.4778360249051376 0.09485506457033702 0.013178373828974315 -0.003590388578049303 -0.981587777794504 -0.025825530238165334 0.18922363906823234 0.3490561582755852 0.07831092012212269 0.01748907136275956 -0.000000000016710958234460005 -0.8456967161188726 -0.5336638121006099 -0.000000000010568147144563737 0.5802419972429453 -0.06851073928423672 0.01988115794084609 -0.000015265503363707348 -0.9971190953762494 0.07585164955234606 0.0001914763773092057 0.39468760147737575 -0.06694328915673688 0.019892244579783842 0.5531051378620689 0.44053910892718434 0.5531051378390749 -0.44053910890208464 0.4454204363453132 0.12768067950318757 0.019900681825556234 0.3367536014331242 0.3364365665383262 -0.6223236612250793 -0.6213861193309173 0.3348463430764306 -0.005428046292204872 0.014892244579783859 0.4360527046439378 0.4360527046119131 0.5566489367310086 0.5566489367721643 0.5123208796112863 0.048396985059461335 0.013178895683499007 0.18674007033737053 0.07778066160679875 0.9792250492851327 -0.014022042038563498 0.49368520352546963 -0.12042605582235051 0.01485784666722833 0.6570803936661248 -0.6570803936287858 -0.2612381218123594 0.261238121797261 0.5038507556120008 -0.09320087214021518 0.01489224457978382 0.698785739053376 0.698785739105755 -0.10815956203636046 -0.10815956202829269 0.55294256754474 0.07309442251744139 0.019787003636022454 0.3012764642646997 -0.37386100383455007 0.6001547447639612 0.6397458278326557 0.5957334854428309 0.08274022055462955 0.01748907789957066 -0.00001852555420797571 -0.6320875478442397 0.7748969811586642 0.00001040425272613921 0.5340372315872663 0.14383545402728332 0.021542971086070662 0.3795176795007075 -0.7064546040461925 0.030362681402304234 0.5966291402088899 0.6368883022891029 -0.026510082740184692 0.019892244304653087 0.8314675632566166 -0.000000000016473063929105087 0.000000000025874253491481112 0.5555732996213049" ctrl="0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483 0.04"/>
  </keyframe>
</mujoco>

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
    <body name="obj0" pos="0.5003787161573707 0.035788485789953056 0.012379892017838826" quat="0.0002564676990433517 -0.9879093136014176 -0.15503259352101173 0.00013141553968058374">
      <freejoint name="obj0_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj0_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj1" pos="0.4690472052864898 -0.053272418704259805 0.014891976675801015" quat="0.524265442910711 0.5242878110841108 0.4745174117365052 0.474448377041334">
      <freejoint name="obj1_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj1_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj2" pos="0.38333093700154436 0.09267577652151414 0.014857846666560417" quat="0.2866204238458833 0.28662042387555403 0.6464122002614912 0.646412200229004">
      <freejoint name="obj2_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj2_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj3" pos="0.57141682161303 -0.058522601180910086 0.012390808514771577" quat="0.5120735979695228 -0.0000002834871801556451 0.0000018394744902640872 0.8589415755795522">
      <freejoint name="obj3_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj3_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj4" pos="0.6171589909944558 -0.012525782942330388 0.014866960451460217" quat="0.6943257575173161 -0.6940207946259541 -0.13428268678291175 0.13496310275451845">
      <freejoint name="obj4_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj4_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj5" pos="0.4400033405489148 0.03148747789011006 0.03697455524539597" quat="0.384002870716591 -0.3045608735189188 -0.8220252217918784 -0.28992930921316545">
      <freejoint name="obj5_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj5_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj5_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj6" pos="0.4042279972109818 -0.06729300532754771 0.01988115794013698" quat="0.6321407499542052 0.000059730524706126895 -0.00018256179703245789 -0.7748535573582853">
      <freejoint name="obj6_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj6_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj7" pos="0.5188227044146245 -0.13687758488467253 0.012300559874451923" quat="0.011482232587270718 0.9501678735031766 0.3095267078960031 -0.03524751900951161">
      <freejoint name="obj7_free"/>
      <inertial pos="0 0 -0.001923716" mass="0.017558338" fullinertia="0.00000207879 0.000003487865 0.000004042826 0 0 0"/>
      <geom name="obj7_g0" type="mesh" mesh="blocks_half_cylinder_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.6 0.1 0.85 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj8" pos="0.31554526863166704 -0.06395131451945156 0.019792765221122006" quat="0.1150566490567216 0.4218816473979758 -0.5674644266950468 0.6976832859774341">
      <freejoint name="obj8_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj8_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj9" pos="0.37890009558375687 -0.16026588737334896 0.019892244304651974" quat="0.9671726392639611 -0.00000000002826328284657783 0.00000000000931978521125346 -0.2541202193041393">
      <freejoint name="obj9_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj9_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj10" pos="0.4143882272931843 0.040706878733254216 0.014987242924312673" quat="0.5847246792964174 -0.5848931076285715 -0.39739941561187336 0.39758119490443194">
      <freejoint name="obj10_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj10_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj10_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj11" pos="0.46192127676969813 0.1117223823652789 0.019810985400713937" quat="0.14199432663810568 0.14299578550133704 0.6931440662827156 0.6920557202339339">
      <freejoint name="obj11_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj11_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj12" pos="0.511276961287062 -0.020504148470910095 0.01989224457978383" quat="0.009963058945933518 -0.7070365884690659 -0.009963058945485123 -0.707036588500845">
      <freejoint name="obj12_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj12_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj13" pos="0.6129018855963515 0.07425901872918995 0.01976415945468808" quat="0.5389754351268071 0.3571979332065064 -0.6098062955620958 -0.45831364668281815">
      <freejoint name="obj13_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj13_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj14" pos="0.4881022259905651 -0.10950811813595784 0.024857847002230236" quat="0.0000000032873322737521004 -0.6909031625084864 -0.7229473148409723 -0.000000005942048131521538">
      <freejoint name="obj14_free"/>
      <inertial pos="0 0 0" mass="0.037457515" fullinertia="0.00001152543 0.00001152543 0.000007443555 0 0 0"/>
      <geom name="obj14_g0" type="cylinder" size="0.02 0.025" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.9 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj15" pos="0.5451091366579576 -0.0954466459868181 0.018046036624870226" quat="0.471439887960046 0.8212391056976259 -0.0425982545895512 0.31858460731665406">
      <freejoint name="obj15_free"/>
      <inertial pos="0 0 -0.006666667" mass="0.018" fullinertia="0.00000295 0.000003475 0.000003225 0 0 0"/>
      <geom name="obj15_g0" type="mesh" mesh="blocks_triangular_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.8 0.2 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj16" pos="0.3485777690066171 -0.1252457270825252 0.021543244364253405" quat="0.3188330760630805 0.31883307607698325 0.6311461555127315 0.6311461554893141">
      <freejoint name="obj16_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj16_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj17" pos="0.4337297726173083 -0.022812696589845922 0.028870880597410116" quat="0.47150963227569825 0.8723485808224968 -0.1139017948966054 -0.06093440183954737">
      <freejoint name="obj17_free"/>
      <inertial pos="0 0 0" mass="0.0389718" fullinertia="0.00001027086 0.00001027069 0.00001014908 0 0 0"/>
      <geom name="obj17_g0" type="mesh" mesh="blocks_hexagonal_prism_c0" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0 0.85 0.9 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj18" pos="0.6150291865845405 0.029188361750921432 0.031729707207200905" quat="0.2672239962176642 0.5682238984734418 0.2585692005222653 0.7340673712884821">
      <freejoint name="obj18_free"/>
      <inertial pos="0 0 0" mass="0.0384" fullinertia="0.00001024 0.00001024 0.00001024 0 0 0"/>
      <geom name="obj18_g0" type="box" size="0.02 0.02 0.02" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.9 0.1 0.1 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj19" pos="0.4705283805477027 0.1156637911886271 0.05476967224128228" quat="0.0010875098195232533 -0.0003740940956541276 -0.7074651520799647 -0.7067472928625">
      <freejoint name="obj19_free"/>
      <inertial pos="0 0 0.002239775" mass="0.031478997" fullinertia="0.000005176576 0.00001380237 0.00001334764 0 0 0"/>
      <geom name="obj19_g0" type="box" size="0.0075 0.015 0.0175" pos="-0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g1" type="box" size="0.0075 0.015 0.0175" pos="0.0225 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g2" type="mesh" mesh="blocks_arch_c2" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g3" type="mesh" mesh="blocks_arch_c3" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g4" type="mesh" mesh="blocks_arch_c4" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g5" type="mesh" mesh="blocks_arch_c5" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g6" type="mesh" mesh="blocks_arch_c6" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g7" type="mesh" mesh="blocks_arch_c7" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g8" type="mesh" mesh="blocks_arch_c8" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
      <geom name="obj19_g9" type="mesh" mesh="blocks_arch_c9" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="1 0.5 0 1" contype="1" conaffinity="3" density="0" group="0"/>
    </body>
    <body name="obj20" pos="0.5895286423645658 -0.16253856899590124 0.014892244579783788" quat="0.6251854275110516 0.6251854274709419 0.330368250965366 0.33036825098650807">
      <freejoint name="obj20_free"/>
      <inertial pos="0 0 0" mass="0.027" fullinertia="0.00000343125 0.00000950625 0.000010125 0 0 0"/>
      <geom name="obj20_g0" type="box" size="0.03 0.015 0.0125" pos="0 0 0" quat="1 0 0 0" friction="0.5 0.005 0.0005" rgba="0.1 0.3 0.95 1" contype="1" conaffinity="3" density="0" group="0"/>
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
    <key name="settled" qpos="-0.0000000000000000015169881488730244 -0.7853981633974483 0.000000000000000006969984754934994 -2.356194490192345 -0.00000000000000004075424024646613 1.5707963267948966 0.7853981633974483 0.04000000000009719 0.039999999999902815 0.5003787161573707 0.035788485789953056 0.012379892017838826 0.0002564676990433516 -0.9879093136014173 -0.15503259352101167 0.00013141553968058368 0.4690472052864898 -0.053272418704259805 0.014891976675801015 0.5242654429107111 0.5242878110841109 0.4745174117365053 0.47444837704133414 0.38333093700154436 0.09267577652151414 0.014857846666560417 0.28662042384588327 0.286620423875554 0.646412200261491 0.6464122002290039 0.57141682161303 -0.058522601180910086 0.012390808514771577 0.512073597969523 -0.0000002834871801556452 0.000001839474490264088 0.8589415755795525 0.6171589909944558 -0.012525782942330388 0.014866960451460217 0.6943257575173164 -0.6940207946259545 -0.1342826867829118 0.1349631027545185 0.4400033405489148 0.03148747789011006 0.03697455524539597 0.384002870716591 -0.3045608735189188 -0.8220252217918784 -0.28992930921316545 0.4042279972109818 -0.06729300532754771 0.01988115794013698 0.6321407499542053 0.00005973052470612691 -0.0001825617970324579 -0.7748535573582855 0.5188227044146245 -0.13687758488467253 0.012300559874451923 0.01148223258727071 0.9501678735031758 0.3095267078960029 -0.035247519009511584 0.31554526863166704 -0.06395131451945156 0.019792765221122006 0.11505664905672157 0.4218816473979757 -0.5674644266950467 0.697683285977434 0.37890009558375687 -0.16026588737334896 0.019892244304651974 0.9671726392639601 -0.0000000000282632828465778 0.00000000000931978521125345 -0.25412021930413903 0.4143882272931843 0.040706878733254216 0.014987242924312673 0.5847246792964176 -0.5848931076285717 -0.39739941561187353 0.3975811949044321 0.46192127676969813 0.1117223823652789 0.019810985400713937 0.1419943266381057 0.14299578550133707 0.6931440662827157 0.692055720233934 0.511276961287062 -0.020504148470910095 0.01989224457978383 -0.009963058945933523 0.7070365884690663 0.009963058945485128 0.7070365885008454 0.6129018855963515 0.07425901872918995 0.01976415945468808 0.5389754351268075 0.3571979332065066 -0.6098062955620962 -0.45831364668281843 0.4881022259905651 -0.10950811813595784 0.024857847002230236 -0.0000000032873322737521004 0.6909031625084864 0.7229473148409723 0.000000005942048131521538 0.5451091366579576 -0.0954466459868181 0.018046036624870226 0.47143988796004593 0.8212391056976258 -0.042598254589551195 0.318584607316654 0.3485777690066171 -0.1252457270825252 0.021543244364253405 0.31883307606308064 0.3188330760769834 0.6311461555127318 0.6311461554893144 0.4337297726173083 -0.022812696589845922 0.028870880597410116 0.4715096322756986 0.8723485808224973 -0.11390179489660547 -0.06093440183954741 0.6150291865845405 0.029188361750921432 0.031729707207200905 0.26722399621766424 0.5682238984734419 0.25856920052226534 0.7340673712884822 0.4705283805477027 0.1156637911886271 0.05476967224128228 -0.001087509819523253 0.00037409409565412747 0.7074651520799646 0.7067472928624999 0.5895286423645658 -0.16253856899590124 0.014892244579783788 -0.6251854275110511 -0.6251854274709414 -0.33036825096536576 -0.33036825098650785" ctrl="0 -0.7853981633974483 0 -2.356194490192345 0 1.5707963267948966 0.7853981633974483 0.04"/>
  </keyframe>
</mujoco>

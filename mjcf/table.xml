<!-- The table (top surface at z = 0, the robot's base plane) and the floor beneath it. -->
<mujoco model="table">
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.35 0.37 0.4" rgb2="0.3 0.32 0.35" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.1" material="floor_mat" contype="1" conaffinity="3"/>
    <geom name="table" type="box" pos="0.45 0 -0.025" size="0.55 0.6 0.025" rgba="0.62 0.55 0.46 1"
          friction="0.6 0.005 0.0001" contype="1" conaffinity="3"/>
  </worldbody>
</mujoco>

<!--
  The table top (z = 0, the robot's base plane) and the floor beneath it. The top is a plane
  (cheaper contacts than a box: a resting block makes 4 instead of up to 8); objects that leave
  its 1.1 m x 1.2 m extent are re-dropped by the scene builder, as if they had fallen off.
  The table carries condim 6 with rolling resistance, so cylinders and cans stop rolling on it;
  object-object contacts stay condim 3 (MuJoCo uses the larger condim of the two geoms).
-->
<mujoco model="table">
  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" rgb1="0.35 0.37 0.4" rgb2="0.3 0.32 0.35" width="256" height="256"/>
    <material name="floor_mat" texture="floor_tex" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <geom name="floor" type="plane" pos="0 0 -0.75" size="3 3 0.1" material="floor_mat" contype="1" conaffinity="3"/>
    <geom name="table" type="plane" pos="0.45 0 0" size="0.55 0.6 0.01" rgba="0.62 0.55 0.46 1"
          friction="0.6 0.005 0.0005" condim="6" contype="1" conaffinity="3"/>
  </worldbody>
</mujoco>

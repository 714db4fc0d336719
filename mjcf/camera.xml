<!--
  The single fixed depth camera, across the table from the robot, looking down at the workspace
  centre (0.5, 0, 0). fovy = 42.5 deg gives fy = 616 px at 480 rows, close to a RealSense D415's
  640x480 intrinsics; the image width follows from the resolution flag with square pixels.
  MuJoCo cameras look along their -z with +y up; the harness converts to the OpenCV frame.
-->
<mujoco model="camera">
  <worldbody>
    <camera name="depth_cam" mode="targetbody" target="workspace_centre" pos="1.05 0.0 0.62" fovy="42.5"/>
    <body name="workspace_centre" pos="0.5 0 0.0"/>
  </worldbody>
</mujoco>

<!-- Lights for MuJoCo's own viewer; the ray-cast camera shades with its own light direction. -->
<mujoco model="lights">
  <worldbody>
    <light name="key" pos="0.5 -0.6 1.6" dir="0 0.35 -1" diffuse="0.8 0.8 0.8" castshadow="true"/>
    <light name="fill" pos="1.2 0.8 1.2" dir="-0.5 -0.5 -1" diffuse="0.35 0.35 0.35" castshadow="false"/>
  </worldbody>
</mujoco>

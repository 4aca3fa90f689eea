<!--
  Rehabilitation scene for `fictel run rehab`: the Panda (../panda.xml) at its home pose with a
  patient's forearm strapped into a brace on its tool. The forearm (1.6 kg: forearm and hand of a
  75 kg adult, REFERENCE §6) moves on three slide joints; the brace, the patient's muscles and the
  weight the patient carries act on it through sim/braced_forearm.h (the scenario puts its brace
  point on the tool site at the start). It has no collision geometry: the brace is the only
  coupling, and the forearm's capsule is drawn for the snapshots only.
-->
<mujoco model="panda-rehab">
  <include file="../panda.xml"/>
  <worldbody>
    <body name="forearm" pos="0.554 0 0.514">
      <joint name="forearm_x" type="slide" axis="1 0 0" damping="0.5"/>
      <joint name="forearm_y" type="slide" axis="0 1 0" damping="0.5"/>
      <joint name="forearm_z" type="slide" axis="0 0 1" damping="0.5"/>
      <inertial pos="0.12 0 0" mass="1.6" diaginertia="0.008 0.008 0.001"/>
      <site name="brace" size="0.012" rgba="0.2 0.8 0.2 1"/>
      <geom name="forearm_capsule" type="capsule" fromto="0 0 0 0.26 0 0" size="0.035"
            contype="0" conaffinity="0" rgba="0.85 0.7 0.6 1"/>
      <geom name="hand_box" type="box" pos="-0.07 0 0" size="0.045 0.04 0.015"
            contype="0" conaffinity="0" rgba="0.85 0.7 0.6 1"/>
    </body>
  </worldbody>
</mujoco>

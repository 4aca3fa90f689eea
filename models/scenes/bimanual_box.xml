<!--
  Two Pandas (../two_pandas.xml) and a 0.2 kg box between their hands, resting on a pedestal at
  (0.5, 0, 0.4) m: the hands, facing each other along y 5 cm from its centre, squeeze it from both
  sides and lift it off. The box's sides are 4.3 cm from its centre, where the finger capsules'
  tips are when the tool centre points are 5 cm out. Friction 1 (rubber pads on the fingers).
-->
<mujoco model="two-pandas-box">
  <include file="../two_pandas.xml"/>
  <!-- Held by friction alone: elliptic cones and a high impedance ratio make MuJoCo's soft
       friction nearly static (with the defaults a squeezed box creeps down the fingers). -->
  <option cone="elliptic" impratio="10"/>
  <worldbody>
    <geom name="pedestal" type="box" pos="0.5 0 0.355" size="0.025 0.025 0.015"
          rgba="0.5 0.5 0.6 1"/>
    <body name="box" pos="0.5 0 0.4">
      <freejoint name="box_free"/>
      <inertial pos="0 0 0" mass="0.2" diaginertia="1.2e-4 6e-5 1.2e-4"/>
      <geom name="box_geom" type="box" size="0.03 0.043 0.03" friction="1 0.01 0.001"
            rgba="0.9 0.7 0.2 1"/>
    </body>
  </worldbody>
</mujoco>

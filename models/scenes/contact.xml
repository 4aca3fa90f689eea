<!--
  Contact scene for `fictel run contact`: the Panda (../panda.xml) at its home pose, a stiff table
  top under the tool (default MuJoCo contact) and a soft block beside it (time constant 0.1 s and a
  low impedance, 0.3 → 0.5 over 2 cm: about 1 cm of penetration at 6 N; priority="1" so that its
  parameters, not a mix with the fingers' defaults, govern the contact). At home the finger tips are at about
  (0.554, 0, 0.514) m; the table top is 2 cm below them on the -y side, the soft block's top 1 cm
  below them on the +y side, so the operator presses down at y < 0, lifts, moves over and presses
  into the block at y > 0.
-->
<mujoco model="panda-contact">
  <include file="../panda.xml"/>
  <worldbody>
    <geom name="stiff_surface" type="box" pos="0.554 -0.08 0.47" size="0.12 0.08 0.025"
          rgba="0.5 0.5 0.6 1"/>
    <geom name="soft_block" type="box" pos="0.554 0.09 0.48" size="0.12 0.07 0.025"
          solref="0.1 1" solimp="0.3 0.5 0.02" priority="1" rgba="0.9 0.6 0.3 1"/>
  </worldbody>
</mujoco>

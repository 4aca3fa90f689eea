<!-- Generated from panda.xml by cmake/TwoArmModel.cmake: edit those, not this file. -->
<mujoco model="two_pandas">
  <compiler angle="radian" autolimits="true"/>
  <!-- Semi-implicit Euler at 1 kHz, the Panda's control rate. Plant faults use MuJoCo's implicit
       joint damping in Euler for the brakes; RK4 would need four times the work per step. -->
  <option timestep="0.001" integrator="Euler" gravity="0 0 -9.81"/>
  <!-- Room for 75 contacts (the tool on a surface makes a few); a scene with more raises it in its
       own file. MuJoCo sizes each data's arena from these (njmax 1000 made it 40 MB, zeroed on
       every allocation: a third of a short run's time went to building the rig). -->
  <size njmax="300" nconmax="75"/>

  <default>
    <default class="panda">
      <joint type="hinge" axis="0 0 1" limited="true"/>
      <geom type="capsule" contype="2" conaffinity="1" condim="3" group="1" mass="0"
            rgba="0.95 0.95 0.95 1"/>
      <motor gear="1" ctrllimited="true"/>
      <!-- Armature: rotor inertia reflected through the gear, N^2 J_rotor. Franka does not publish
           it and Gaz et al. identify link-side parameters only, so these are order-of-magnitude
           estimates: harmonic-drive-class ratio N ~ 100 and frameless BLDC rotors of
           ~1e-5 kg m^2 (87 Nm drives, j1-4) and ~2.5e-6 kg m^2 (12 Nm drives, j5-7). -->
      <default class="panda_big">
        <joint armature="0.1"/>
        <motor ctrlrange="-87 87"/>
      </default>
      <default class="panda_small">
        <joint armature="0.025"/>
        <motor ctrlrange="-12 12"/>
      </default>
      <default class="panda_dark">
        <geom rgba="0.25 0.25 0.25 1"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.3 0.4" rgb2="0.1 0.2 0.3"
             width="512" height="512"/>
    <material name="grid" texture="grid" texrepeat="4 4" reflectance="0.1"/>
  </asset>

  <worldbody>
    <light name="top" pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.05" material="grid"/>

    <!-- left_arm, base at (0 0.35 0) -->
    <body name="left_link0" pos="0 0.35 0" childclass="panda">
      <inertial pos="0 0 0.07" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom name="left_link0_col0" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.09"/>
      <geom name="left_link0_col1" fromto="-0.13 0 0.06 0 0 0.06" size="0.06" class="panda_dark"/>

      <body name="left_link1" pos="0 0 0.333">
        <inertial pos="3.875e-3 2.081e-3 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 9.117e-3 -1.39e-4 6.772e-3 1.9169e-2"/>
        <joint name="left_joint1" class="panda_big" range="-2.8973 2.8973"/>
        <geom name="left_link1_col0" fromto="0 0 -0.19 0 0 -0.06" size="0.06"/>
        <geom name="left_link1_col1" fromto="0 -0.06 0 0 0.06 0" size="0.06"/>

        <body name="left_link2" axisangle="1 0 0 -1.5707963267948966">
          <inertial pos="-3.141e-3 -2.872e-2 3.495e-3" mass="0.646926"
                    fullinertia="7.962e-3 2.811e-2 2.5995e-2 -3.925e-3 1.0254e-2 7.04e-4"/>
          <joint name="left_joint2" class="panda_big" range="-1.7628 1.7628"/>
          <geom name="left_link2_col0" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
          <geom name="left_link2_col1" fromto="0 0 0 0 -0.19 0" size="0.06"/>

          <body name="left_link3" pos="0 -0.316 0" axisangle="1 0 0 1.5707963267948966">
            <inertial pos="2.7518e-2 3.9252e-2 -6.6502e-2" mass="3.228604"
                      fullinertia="3.7242e-2 3.6155e-2 1.083e-2 -4.761e-3 -1.1396e-2 -1.2805e-2"/>
            <joint name="left_joint3" class="panda_big" range="-2.8973 2.8973"/>
            <geom name="left_link3_col0" fromto="0 0 -0.13 0 0 -0.02" size="0.06"/>
            <geom name="left_link3_col1" fromto="0 0 0 0.0825 0 0" size="0.055"/>

            <body name="left_link4" pos="0.0825 0 0" axisangle="1 0 0 1.5707963267948966">
              <inertial pos="-5.317e-2 1.04419e-1 2.7454e-2" mass="3.587895"
                        fullinertia="2.5853e-2 1.9552e-2 2.8323e-2 7.796e-3 -1.332e-3 8.641e-3"/>
              <joint name="left_joint4" class="panda_big" range="-3.0718 -0.0698"/>
              <geom name="left_link4_col0" fromto="0 0 -0.055 0 0 0.055" size="0.055"
                    class="panda_dark"/>
              <geom name="left_link4_col1" fromto="0 0 0 -0.0825 0.11 0" size="0.055"/>

              <body name="left_link5" pos="-0.0825 0.384 0" axisangle="1 0 0 -1.5707963267948966">
                <inertial pos="-1.1953e-2 4.1065e-2 -3.8437e-2" mass="1.225946"
                          fullinertia="3.5549e-2 2.9474e-2 8.627e-3 -2.117e-3 -4.037e-3 2.29e-4"/>
                <joint name="left_joint5" class="panda_small" range="-2.8973 2.8973"/>
                <geom name="left_link5_col0" fromto="0 0 -0.27 0 0 -0.06" size="0.05"/>
                <geom name="left_link5_col1" fromto="0 0.07 -0.22 0 0.07 -0.12" size="0.035"/>

                <body name="left_link6" axisangle="1 0 0 1.5707963267948966">
                  <inertial pos="6.0149e-2 -1.4117e-2 -1.0517e-2" mass="1.666555"
                            fullinertia="1.964e-3 4.354e-3 5.433e-3 1.09e-4 -1.158e-3 3.41e-4"/>
                  <joint name="left_joint6" class="panda_small" range="-0.0175 3.7525"/>
                  <geom name="left_link6_col0" fromto="0 0 -0.05 0 0 0.05" size="0.05"
                        class="panda_dark"/>
                  <geom name="left_link6_col1" fromto="0 0 0 0.088 0 0" size="0.045"/>

                  <body name="left_link7" pos="0.088 0 0" axisangle="1 0 0 1.5707963267948966">
                    <inertial pos="1.0517e-2 -4.252e-3 6.1597e-2" mass="0.735522"
                              fullinertia="1.2516e-2 1.0027e-2 4.815e-3 -4.28e-4 -1.196e-3 -7.41e-4"/>
                    <joint name="left_joint7" class="panda_small" range="-2.8973 2.8973"/>
                    <geom name="left_link7_col0" fromto="0 0 -0.03 0 0 0.06" size="0.045"
                          class="panda_dark"/>
                    <geom name="left_link7_col1" type="cylinder" fromto="0 0 0.06 0 0 0.107"
                          size="0.04"/>
                    <!-- The DH flange frame: d = 0.107 along z7, no rotation. -->
                    <site name="left_flange" pos="0 0 0.107" size="0.01" rgba="1 0 0 1"/>

                    <!-- Everything mounted after the flange. Swap this body to change tool. -->
                    <body name="left_tool" pos="0 0 0.107" axisangle="0 0 1 -0.7853981633974483">
                      <!-- Mass and COM: franka_ros. The principal inertia is franka_ros's diagonal
                           hand inertia (not in REFERENCE.md; small next to the armature). -->
                      <inertial pos="0 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                      <!-- F/T sensor frame: at the flange, aligned with the flange frame (undoes
                           the tool's -pi/4) so raw readings do not depend on the tool mount. -->
                      <site name="left_ft_sensor" axisangle="0 0 1 0.7853981633974483" size="0.012"
                            rgba="0 1 0 1"/>
                      <!-- Mechanical interface of the tool: the flange point, tool orientation. -->
                      <site name="left_tool_mount" size="0.008" rgba="0 0 1 1"/>
                      <!-- Tool centre point of the Franka hand (0.1034 m along the flange z). -->
                      <site name="left_ee" pos="0 0 0.1034" size="0.01" rgba="1 1 0 1"/>
                      <geom name="left_hand_col0" type="cylinder" fromto="0 0 0 0 0 0.02" size="0.035"
                            class="panda_dark"/>
                      <geom name="left_hand_col1" fromto="0 -0.075 0.04 0 0.075 0.04" size="0.03"/>
                      <geom name="left_finger_left_col" fromto="0 0.02 0.065 0 0.02 0.1" size="0.01"
                            class="panda_dark"/>
                      <geom name="left_finger_right_col" fromto="0 -0.02 0.065 0 -0.02 0.1"
                            size="0.01" class="panda_dark"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- right_arm, base at (0 -0.35 0) -->
    <body name="right_link0" pos="0 -0.35 0" childclass="panda">
      <inertial pos="0 0 0.07" mass="1" diaginertia="0.01 0.01 0.01"/>
      <geom name="right_link0_col0" type="cylinder" fromto="0 0 0 0 0 0.14" size="0.09"/>
      <geom name="right_link0_col1" fromto="-0.13 0 0.06 0 0 0.06" size="0.06" class="panda_dark"/>

      <body name="right_link1" pos="0 0 0.333">
        <inertial pos="3.875e-3 2.081e-3 -0.04762" mass="4.970684"
                  fullinertia="0.70337 0.70661 9.117e-3 -1.39e-4 6.772e-3 1.9169e-2"/>
        <joint name="right_joint1" class="panda_big" range="-2.8973 2.8973"/>
        <geom name="right_link1_col0" fromto="0 0 -0.19 0 0 -0.06" size="0.06"/>
        <geom name="right_link1_col1" fromto="0 -0.06 0 0 0.06 0" size="0.06"/>

        <body name="right_link2" axisangle="1 0 0 -1.5707963267948966">
          <inertial pos="-3.141e-3 -2.872e-2 3.495e-3" mass="0.646926"
                    fullinertia="7.962e-3 2.811e-2 2.5995e-2 -3.925e-3 1.0254e-2 7.04e-4"/>
          <joint name="right_joint2" class="panda_big" range="-1.7628 1.7628"/>
          <geom name="right_link2_col0" fromto="0 0 -0.06 0 0 0.06" size="0.06"/>
          <geom name="right_link2_col1" fromto="0 0 0 0 -0.19 0" size="0.06"/>

          <body name="right_link3" pos="0 -0.316 0" axisangle="1 0 0 1.5707963267948966">
            <inertial pos="2.7518e-2 3.9252e-2 -6.6502e-2" mass="3.228604"
                      fullinertia="3.7242e-2 3.6155e-2 1.083e-2 -4.761e-3 -1.1396e-2 -1.2805e-2"/>
            <joint name="right_joint3" class="panda_big" range="-2.8973 2.8973"/>
            <geom name="right_link3_col0" fromto="0 0 -0.13 0 0 -0.02" size="0.06"/>
            <geom name="right_link3_col1" fromto="0 0 0 0.0825 0 0" size="0.055"/>

            <body name="right_link4" pos="0.0825 0 0" axisangle="1 0 0 1.5707963267948966">
              <inertial pos="-5.317e-2 1.04419e-1 2.7454e-2" mass="3.587895"
                        fullinertia="2.5853e-2 1.9552e-2 2.8323e-2 7.796e-3 -1.332e-3 8.641e-3"/>
              <joint name="right_joint4" class="panda_big" range="-3.0718 -0.0698"/>
              <geom name="right_link4_col0" fromto="0 0 -0.055 0 0 0.055" size="0.055"
                    class="panda_dark"/>
              <geom name="right_link4_col1" fromto="0 0 0 -0.0825 0.11 0" size="0.055"/>

              <body name="right_link5" pos="-0.0825 0.384 0" axisangle="1 0 0 -1.5707963267948966">
                <inertial pos="-1.1953e-2 4.1065e-2 -3.8437e-2" mass="1.225946"
                          fullinertia="3.5549e-2 2.9474e-2 8.627e-3 -2.117e-3 -4.037e-3 2.29e-4"/>
                <joint name="right_joint5" class="panda_small" range="-2.8973 2.8973"/>
                <geom name="right_link5_col0" fromto="0 0 -0.27 0 0 -0.06" size="0.05"/>
                <geom name="right_link5_col1" fromto="0 0.07 -0.22 0 0.07 -0.12" size="0.035"/>

                <body name="right_link6" axisangle="1 0 0 1.5707963267948966">
                  <inertial pos="6.0149e-2 -1.4117e-2 -1.0517e-2" mass="1.666555"
                            fullinertia="1.964e-3 4.354e-3 5.433e-3 1.09e-4 -1.158e-3 3.41e-4"/>
                  <joint name="right_joint6" class="panda_small" range="-0.0175 3.7525"/>
                  <geom name="right_link6_col0" fromto="0 0 -0.05 0 0 0.05" size="0.05"
                        class="panda_dark"/>
                  <geom name="right_link6_col1" fromto="0 0 0 0.088 0 0" size="0.045"/>

                  <body name="right_link7" pos="0.088 0 0" axisangle="1 0 0 1.5707963267948966">
                    <inertial pos="1.0517e-2 -4.252e-3 6.1597e-2" mass="0.735522"
                              fullinertia="1.2516e-2 1.0027e-2 4.815e-3 -4.28e-4 -1.196e-3 -7.41e-4"/>
                    <joint name="right_joint7" class="panda_small" range="-2.8973 2.8973"/>
                    <geom name="right_link7_col0" fromto="0 0 -0.03 0 0 0.06" size="0.045"
                          class="panda_dark"/>
                    <geom name="right_link7_col1" type="cylinder" fromto="0 0 0.06 0 0 0.107"
                          size="0.04"/>
                    <!-- The DH flange frame: d = 0.107 along z7, no rotation. -->
                    <site name="right_flange" pos="0 0 0.107" size="0.01" rgba="1 0 0 1"/>

                    <!-- Everything mounted after the flange. Swap this body to change tool. -->
                    <body name="right_tool" pos="0 0 0.107" axisangle="0 0 1 -0.7853981633974483">
                      <!-- Mass and COM: franka_ros. The principal inertia is franka_ros's diagonal
                           hand inertia (not in REFERENCE.md; small next to the armature). -->
                      <inertial pos="0 0 0.03" mass="0.73" diaginertia="0.001 0.0025 0.0017"/>
                      <!-- F/T sensor frame: at the flange, aligned with the flange frame (undoes
                           the tool's -pi/4) so raw readings do not depend on the tool mount. -->
                      <site name="right_ft_sensor" axisangle="0 0 1 0.7853981633974483" size="0.012"
                            rgba="0 1 0 1"/>
                      <!-- Mechanical interface of the tool: the flange point, tool orientation. -->
                      <site name="right_tool_mount" size="0.008" rgba="0 0 1 1"/>
                      <!-- Tool centre point of the Franka hand (0.1034 m along the flange z). -->
                      <site name="right_ee" pos="0 0 0.1034" size="0.01" rgba="1 1 0 1"/>
                      <geom name="right_hand_col0" type="cylinder" fromto="0 0 0 0 0 0.02" size="0.035"
                            class="panda_dark"/>
                      <geom name="right_hand_col1" fromto="0 -0.075 0.04 0 0.075 0.04" size="0.03"/>
                      <geom name="right_finger_left_col" fromto="0 0.02 0.065 0 0.02 0.1" size="0.01"
                            class="panda_dark"/>
                      <geom name="right_finger_right_col" fromto="0 -0.02 0.065 0 -0.02 0.1"
                            size="0.01" class="panda_dark"/>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="left_motor1" joint="left_joint1" class="panda_big"/>
    <motor name="left_motor2" joint="left_joint2" class="panda_big"/>
    <motor name="left_motor3" joint="left_joint3" class="panda_big"/>
    <motor name="left_motor4" joint="left_joint4" class="panda_big"/>
    <motor name="left_motor5" joint="left_joint5" class="panda_small"/>
    <motor name="left_motor6" joint="left_joint6" class="panda_small"/>
    <motor name="left_motor7" joint="left_joint7" class="panda_small"/>
    <motor name="right_motor1" joint="right_joint1" class="panda_big"/>
    <motor name="right_motor2" joint="right_joint2" class="panda_big"/>
    <motor name="right_motor3" joint="right_joint3" class="panda_big"/>
    <motor name="right_motor4" joint="right_joint4" class="panda_big"/>
    <motor name="right_motor5" joint="right_joint5" class="panda_small"/>
    <motor name="right_motor6" joint="right_joint6" class="panda_small"/>
    <motor name="right_motor7" joint="right_joint7" class="panda_small"/>
  </actuator>

  <sensor>
    <!-- Interaction of the tool with link7, in the ft_sensor frame (see sim/arm_plant.h for the
         sign and for the external wrench derived from it). -->
    <force name="left_ft_force" site="left_ft_sensor"/>
    <torque name="left_ft_torque" site="left_ft_sensor"/>
    <!-- Interaction of the tool with link7, in the ft_sensor frame (see sim/arm_plant.h for the
         sign and for the external wrench derived from it). -->
    <force name="right_ft_force" site="right_ft_sensor"/>
    <torque name="right_ft_torque" site="right_ft_sensor"/>
  </sensor>
</mujoco>

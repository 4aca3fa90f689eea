# Writes models/two_pandas.xml, the two-arm model, from models/panda.xml: MJCF 2.2.2 has no way to
# include one file twice under different names, and a hand-kept copy of the arm would drift from
# the one-arm model. Run as a script:
#   cmake -DPANDA=models/panda.xml -DOUT=models/two_pandas.xml -P cmake/TwoArmModel.cmake
#   ... -DCHECK=ON   fails when OUT is not what this script writes (a test runs it that way)
#
# Every name in the arm's body tree, its motors and its sensors gets the prefix `left_` or
# `right_`, and so do the joint and site references; defaults, assets, options and the floor
# appear once. The bases: side by side, 0.7 m apart along y, both facing +x (left at +y), so their
# workspaces overlap over x ≈ 0.4–0.7 m at y ≈ 0 where a shared object is held.
cmake_minimum_required(VERSION 3.20)

if(NOT DEFINED PANDA OR NOT DEFINED OUT)
  message(FATAL_ERROR "TwoArmModel.cmake: set -DPANDA=<panda.xml> and -DOUT=<two_pandas.xml>")
endif()
file(READ "${PANDA}" src)

# Returns in `out` the text of `text` from `begin` up to (not including) `end`; both must exist.
function(slice text begin end out)
  string(FIND "${text}" "${begin}" b)
  string(FIND "${text}" "${end}" e REVERSE)
  if(b LESS 0 OR e LESS 0 OR e LESS b)
    message(FATAL_ERROR "TwoArmModel.cmake: ${PANDA} has no '${begin}' ... '${end}'")
  endif()
  math(EXPR n "${e} - ${b}")
  string(SUBSTRING "${text}" ${b} ${n} s)
  set(${out} "${s}" PARENT_SCOPE)
endfunction()

slice("${src}" "<mujoco model=" "<worldbody>" head)
slice("${src}" "<worldbody>" "<!-- Base," world_statics)
slice("${src}" "<body name=\"link0\"" "</worldbody>" arm)
slice("${src}" "<actuator>" "</actuator>" actuators)
slice("${src}" "<sensor>" "</sensor>" sensors)
string(REPLACE "<worldbody>" "" world_statics "${world_statics}")
string(REPLACE "<actuator>" "" actuators "${actuators}")
string(REPLACE "<sensor>" "" sensors "${sensors}")
string(REPLACE "<mujoco model=\"panda\">" "<mujoco model=\"two_pandas\">" head "${head}")

function(prefixed text prefix out)
  string(REGEX REPLACE " (name|joint|site)=\"" " \\1=\"${prefix}" t "${text}")
  set(${out} "${t}" PARENT_SCOPE)
endfunction()

function(mounted_arm prefix pos out)
  prefixed("${arm}" "${prefix}" a)
  string(REPLACE "<body name=\"${prefix}link0\"" "<body name=\"${prefix}link0\" pos=\"${pos}\""
                 a "${a}")
  string(STRIP "${a}" a)
  set(${out} "    <!-- ${prefix}arm, base at (${pos}) -->\n    ${a}\n" PARENT_SCOPE)
endfunction()

mounted_arm("left_" "0 0.35 0" left)
mounted_arm("right_" "0 -0.35 0" right)
prefixed("${actuators}" "left_" act_l)
prefixed("${actuators}" "right_" act_r)
prefixed("${sensors}" "left_" sen_l)
prefixed("${sensors}" "right_" sen_r)
string(STRIP "${world_statics}" world_statics)
string(STRIP "${act_l}" act_l)
string(STRIP "${act_r}" act_r)
string(STRIP "${sen_l}" sen_l)
string(STRIP "${sen_r}" sen_r)

set(text "<!-- Generated from panda.xml by cmake/TwoArmModel.cmake: edit those, not this file. -->
${head}<worldbody>
    ${world_statics}

${left}
${right}  </worldbody>

  <actuator>
    ${act_l}
    ${act_r}
  </actuator>

  <sensor>
    ${sen_l}
    ${sen_r}
  </sensor>
</mujoco>
")

if(CHECK)
  if(NOT EXISTS "${OUT}")
    message(FATAL_ERROR "${OUT} is missing: run cmake -DPANDA=${PANDA} -DOUT=${OUT} -P "
                        "cmake/TwoArmModel.cmake")
  endif()
  file(READ "${OUT}" current)
  if(NOT current STREQUAL text)
    message(FATAL_ERROR "${OUT} is out of date with ${PANDA}: run cmake -DPANDA=${PANDA} "
                        "-DOUT=${OUT} -P cmake/TwoArmModel.cmake")
  endif()
else()
  file(WRITE "${OUT}" "${text}")
endif()

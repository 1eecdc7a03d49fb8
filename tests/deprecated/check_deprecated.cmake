# Every renamed public name still compiles for one release but is deprecated: each use of an
# old name below must fail under -Werror=deprecated-declarations, and the same calls by
# their new names must compile with no diagnostic. Run by ctest ("deprecated names: ...")
# with COMPILER and FLAGS (a ;-list with the include directories), in WORK.
set(old_calls
  "(void)hamilton::degrees(90.0)\;"
  "(void)hamilton::degrees(90)\;"
  "(void)hamilton::to_degrees(1.0)\;"
  "(void)trajectory.angular_velocity_world(std::size_t(0)).norm()\;"
  "(void)trajectory.angular_velocity_body(std::size_t(0)).norm()\;"
  "hamilton::batch::multiply(q.data(), q.data(), out.data(), q.size())\;"
  "hamilton::batch::rotate(q[0], v.data(), vout.data(), v.size())\;"
  "hamilton::batch::rotate(q.data(), v.data(), vout.data(), v.size())\;"
  "hamilton::batch::to_rotation_matrix(q.data(), m.data(), q.size())\;"
  "hamilton::batch::from_rotation_matrix(m.data(), out.data(), m.size())\;"
  "hamilton::batch::slerp(q.data(), q.data(), t.data(), out.data(), q.size())\;"
  "hamilton::batch::slerp(q[0], q[1], t.data(), out.data(), t.size())\;"
  "(void)hamilton::omega_phi_kappa_from_ins(hamilton::RollPitchHeading<double>{0.1, 0.2, 0.3}, 0.01)\;"
  "(void)hamilton::ins_from_omega_phi_kappa(0.1, 0.2, 0.3, 0.01)\;")
set(new_calls
  "(void)hamilton::deg_to_rad(90.0)\;"
  "(void)hamilton::deg_to_rad(90)\;"
  "(void)hamilton::rad_to_deg(1.0)\;"
  "(void)trajectory.segment_angular_velocity_world(std::size_t(0)).norm()\;"
  "(void)trajectory.segment_angular_velocity_body(std::size_t(0)).norm()\;"
  "hamilton::batch::multiply(q.data(), q.data(), q.size(), out.data())\;"
  "hamilton::batch::rotate(q[0], v.data(), v.size(), vout.data())\;"
  "hamilton::batch::rotate(q.data(), v.data(), v.size(), vout.data())\;"
  "hamilton::batch::to_rotation_matrix(q.data(), q.size(), m.data())\;"
  "hamilton::batch::from_rotation_matrix(m.data(), m.size(), out.data())\;"
  "hamilton::batch::slerp(q.data(), q.data(), t.data(), q.size(), out.data())\;"
  "hamilton::batch::slerp(q[0], q[1], t.data(), t.size(), out.data())\;"
  "(void)hamilton::ins_to_omega_phi_kappa(hamilton::RollPitchHeading<double>{0.1, 0.2, 0.3}, 0.01)\;"
  "(void)hamilton::omega_phi_kappa_to_ins(0.1, 0.2, 0.3, 0.01)\;")
set(prologue "#include <hamilton/hamilton.hpp>\n#include <cstddef>\n#include <vector>\n\nint main() {\n"
             "  std::vector<hamilton::Quaterniond> q(2), out(2);\n  std::vector<Eigen::Vector3d> v(2), vout(2);\n"
             "  std::vector<Eigen::Matrix3d> m(2);\n  std::vector<double> t(2, 0.5);\n"
             "  const hamilton::AttitudeTrajectory<double> trajectory({0.0, 1.0}, {q[0], q[1]});\n")
# (lines 1-10 are the prologue; call k is on line 10 + k.)
function(write_program file calls)
  set(text "${prologue}")
  foreach(call IN LISTS calls)
    string(APPEND text "  ${call}\n")
  endforeach()
  string(APPEND text "  return 0;\n}\n")
  file(WRITE ${file} "${text}")
endfunction()
write_program(${WORK}/old_names.cpp "${old_calls}")
write_program(${WORK}/new_names.cpp "${new_calls}")

execute_process(COMMAND ${COMPILER} ${FLAGS} -Werror=deprecated-declarations -fsyntax-only ${WORK}/new_names.cpp
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0 OR NOT "${out}${err}" STREQUAL "")
  message(FATAL_ERROR "the new names do not compile silently with ${COMPILER}:\n${out}${err}")
endif()
execute_process(COMMAND ${COMPILER} ${FLAGS} -Werror=deprecated-declarations -fsyntax-only ${WORK}/old_names.cpp
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
  message(FATAL_ERROR "the old names compile under -Werror=deprecated-declarations with ${COMPILER}")
endif()
list(LENGTH old_calls count)
foreach(k RANGE 1 ${count})
  math(EXPR line "10 + ${k}")
  math(EXPR index "${k} - 1")
  list(GET old_calls ${index} call)
  string(REGEX MATCH "old_names\\.cpp:${line}:[0-9]+: (error|warning): [^\n]*deprecated" hit "${err}")
  if(hit STREQUAL "")
    message(FATAL_ERROR "no deprecation error for line ${line} (${call}) with ${COMPILER}:\n${err}")
  endif()
endforeach()

# thin command-line front ends: parse (CLI11), call the libraries, print. No physics here.
add_library(ftire_app_common STATIC common/app.cpp common/static_output.cpp)
target_include_directories(ftire_app_common PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/common")
target_link_libraries(ftire_app_common PUBLIC ftire::ftire CLI11::CLI11 PRIVATE ftire_build_flags)

# ftire_add_app(NAME SOURCE LIBS...): one tool, linked to the libraries it uses
function(ftire_add_app name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ftire_app_common ${ARGN} ftire::ftire ftire_build_flags)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
endfunction()

ftire_add_app(fetire-calc fetire_calc.cpp fetire::fetire)
ftire_add_app(ftire-sim ftire_sim.cpp)
ftire_add_app(ftire-fit ftire_fit.cpp)
ftire_add_app(ftire-estimate ftire_estimate.cpp)

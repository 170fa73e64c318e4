# poecal_library(TARGET NAME): TARGET is poecal::NAME in the build and in the
# installed package: its alias, export name, public include folder (the
# source tree's include/ or the prefix's), warnings, and install rules.
function(poecal_library target name)
  add_library(poecal::${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:poecal_warnings>)
  install(TARGETS ${target} EXPORT poecalTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
endfunction()

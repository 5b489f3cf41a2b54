# Warnings on every target of this project (not on a parent project's):
# -Wall -Wextra, and -Werror with ESOC_WERROR (off by default so that a newer
# compiler's new warning does not break a user's build; CI turns it on).
option(ESOC_WERROR "Treat compiler warnings as errors in esoc-lam's targets" OFF)
add_library(esoc_warnings INTERFACE)
target_compile_options(esoc_warnings INTERFACE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra;$<$<BOOL:${ESOC_WERROR}>:-Werror>>")

# Links esoc_warnings privately into every library and executable defined
# under `dir`, so no target can be left out by forgetting it.
function(esoc_warnings_for_targets dir)
  get_property(targets DIRECTORY "${dir}" PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type MATCHES "^(STATIC_LIBRARY|SHARED_LIBRARY|OBJECT_LIBRARY|EXECUTABLE)$")
      target_link_libraries(${t} PRIVATE esoc_warnings)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY "${dir}" PROPERTY SUBDIRECTORIES)
  foreach(d IN LISTS subdirs)
    esoc_warnings_for_targets("${d}")
  endforeach()
endfunction()

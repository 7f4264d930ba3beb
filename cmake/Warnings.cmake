# Warning and sanitizer flags for oversea's own targets (never for dependencies).
add_library(oversea_warnings INTERFACE)
target_compile_options(oversea_warnings INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports -Wrestrict inside libstdc++'s std::string at -O2/-O3 for plain
# string concatenation (GCC bug 105329, a false positive); it is off only there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(oversea_warnings INTERFACE -Wno-restrict)
endif()
if(OVERSEA_WERROR)
  target_compile_options(oversea_warnings INTERFACE -Werror)
endif()
if(OVERSEA_SANITIZE)
  target_compile_options(oversea_warnings INTERFACE -fsanitize=address,undefined
                                                    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(oversea_warnings INTERFACE -fsanitize=address,undefined)
endif()

# oversea_module(name SOURCES ... DEPENDS ...): one library per module folder.
# Include paths are rooted at src/ and at the repository root, so headers are
# included as "core/Error.hpp", "grids/CartesianBox.hpp", ...
function(oversea_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  if(NOT M_SOURCES)
    # A module folder may wait for the issue that fills it (DESIGN.md).
    set(M_SOURCES ${PROJECT_BINARY_DIR}/empty_module_${name}.cpp)
    file(WRITE ${M_SOURCES} "// ${name}: no sources yet\n")
  endif()
  add_library(oversea_${name} ${M_SOURCES})
  target_include_directories(oversea_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(oversea_${name} PUBLIC ${M_DEPENDS} PRIVATE oversea_warnings ${M_PRIVATE_DEPENDS})
endfunction()

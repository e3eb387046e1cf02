# Third-party code: header-only Debian packages (nlohmann-json, Catch2, Eigen) and Box2D 2.4.1
# compiled from Debian's source package in third_party/ (unpacked and patched by scripts/setup).

if(NOT EXISTS "${KGP_THIRD_PARTY_DIR}/box2d-2.4.1/.kgp-patched")
  message(FATAL_ERROR "third_party/box2d-2.4.1 is missing or unpatched: run scripts/setup first")
endif()

# Emscripten has its own sysroot and must never see /usr/include (glibc's headers break it), so
# the header-only packages are reached through a folder that holds only links to them.
set(KGP_HEADER_DEPS_DIR "${CMAKE_BINARY_DIR}/header-deps")
file(MAKE_DIRECTORY "${KGP_HEADER_DEPS_DIR}")
foreach(pair "nlohmann=/usr/include/nlohmann" "catch2=/usr/include/catch2" "Eigen=/usr/include/eigen3/Eigen")
  string(REPLACE "=" ";" parts "${pair}")
  list(GET parts 0 name)
  list(GET parts 1 target)
  if(NOT EXISTS "${target}")
    message(FATAL_ERROR "${target} not found: run scripts/setup first")
  endif()
  if(NOT EXISTS "${KGP_HEADER_DEPS_DIR}/${name}")
    file(CREATE_LINK "${target}" "${KGP_HEADER_DEPS_DIR}/${name}" SYMBOLIC)
  endif()
endforeach()

add_library(kgp_header_deps INTERFACE)
target_include_directories(kgp_header_deps SYSTEM INTERFACE "${KGP_HEADER_DEPS_DIR}")

# Box2D, built with the project's flags; its trigonometry routed to core/base/det_math, and its
# profiling timer replaced by one that never reads the clock (cmake/box2d_timer.cpp).
set(BOX2D_DIR "${KGP_THIRD_PARTY_DIR}/box2d-2.4.1")
file(GLOB BOX2D_SOURCES CONFIGURE_DEPENDS "${BOX2D_DIR}/src/*/*.cpp")
list(FILTER BOX2D_SOURCES EXCLUDE REGEX "/b2_timer\\.cpp$")
add_library(box2d STATIC ${BOX2D_SOURCES} "${CMAKE_SOURCE_DIR}/cmake/box2d_det_trig.cpp"
                         "${CMAKE_SOURCE_DIR}/cmake/box2d_timer.cpp")
target_include_directories(box2d SYSTEM PUBLIC "${BOX2D_DIR}/include")
target_include_directories(box2d PRIVATE "${BOX2D_DIR}/src" "${CMAKE_SOURCE_DIR}")
target_link_libraries(box2d PUBLIC kgp_base)

# Dear ImGui 1.86 for the viewer: the library itself and its std::string helpers. The platform
# backends (GLFW, OpenGL 3) are compiled by the shells that use them (web/, native/gui/).
if(KGP_BUILD_VIEWER)
  set(IMGUI_DIR "${KGP_THIRD_PARTY_DIR}/imgui-1.86")
  if(NOT EXISTS "${IMGUI_DIR}/imgui.cpp")
    message(FATAL_ERROR "third_party/imgui-1.86 is missing: run scripts/setup first")
  endif()
  add_library(imgui STATIC "${IMGUI_DIR}/imgui.cpp" "${IMGUI_DIR}/imgui_draw.cpp" "${IMGUI_DIR}/imgui_tables.cpp"
                           "${IMGUI_DIR}/imgui_widgets.cpp" "${IMGUI_DIR}/misc/cpp/imgui_stdlib.cpp")
  target_include_directories(imgui SYSTEM PUBLIC "${IMGUI_DIR}")
  target_compile_definitions(imgui PUBLIC IMGUI_DISABLE_OBSOLETE_FUNCTIONS)
endif()

# The portable core: no platform includes (no GL, GLFW, emscripten, <filesystem>).
# kgp_viewer (viewer/) adds the Dear ImGui panels on top of it; it includes no backend either.
# kgp_base has no dependencies (Box2D's trig hooks link against it); kgp_core is the rest.

file(GLOB KGP_BASE_SOURCES CONFIGURE_DEPENDS base/*.cpp)
add_library(kgp_base STATIC ${KGP_BASE_SOURCES})
target_include_directories(kgp_base PUBLIC "${CMAKE_SOURCE_DIR}")
target_link_libraries(kgp_base PUBLIC kgp_header_deps)
target_compile_options(kgp_base PRIVATE ${KGP_WARNINGS})

# One folder per module; each adds its sources with a glob so modules can grow independently.
file(GLOB KGP_CORE_SOURCES CONFIGURE_DEPENDS sim/*.cpp fitness/*.cpp gp/*.cpp exp/*.cpp)
add_library(kgp_core STATIC ${KGP_CORE_SOURCES})
target_link_libraries(kgp_core PUBLIC kgp_base box2d)
target_compile_options(kgp_core PRIVATE ${KGP_WARNINGS})
# Eigen's vectorised kernels may add in another order than its scalar ones: off, so native and
# WebAssembly networks (gp/nn_network.cpp) compute the same bits.
target_compile_definitions(kgp_core PUBLIC EIGEN_DONT_VECTORIZE EIGEN_MPL2_ONLY)

# The viewer: Dear ImGui windows over exp::Run; the shells supply the window and the backends.
if(KGP_BUILD_VIEWER)
  file(GLOB KGP_VIEWER_SOURCES CONFIGURE_DEPENDS viewer/*.cpp)
  add_library(kgp_viewer STATIC ${KGP_VIEWER_SOURCES})
  target_link_libraries(kgp_viewer PUBLIC kgp_core imgui)
  target_compile_options(kgp_viewer PRIVATE ${KGP_WARNINGS})
endif()

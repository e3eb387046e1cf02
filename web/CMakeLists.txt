# The browser app: kgp-web.{js,wasm,data} (core + viewer + Emscripten's GLFW on WebGL2, assets
# packaged under /assets) next to our own index.html and kgp.js, all in <build>/app/ — a
# folder any static file server can serve; nothing is fetched from the network at run time.
set(KGP_WEB_DIR "${CMAKE_BINARY_DIR}/app")
add_executable(kgp-web main.cpp)
target_link_libraries(kgp-web PRIVATE kgp_shell)
target_compile_options(kgp-web PRIVATE ${KGP_WARNINGS} -Wno-gnu-zero-variadic-macro-arguments)  # EM_ASM without arguments
file(GLOB_RECURSE KGP_WEB_ASSETS CONFIGURE_DEPENDS "${CMAKE_SOURCE_DIR}/assets/*")
target_link_options(kgp-web PRIVATE -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString
                    "--preload-file=${CMAKE_SOURCE_DIR}/assets@/assets")
set_target_properties(kgp-web PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${KGP_WEB_DIR}" SUFFIX ".js"
                      LINK_DEPENDS "${KGP_WEB_ASSETS}")

# The page and its glue, copied beside the build output.
set(KGP_WEB_PAGE_FILES index.html kgp.js share_link.js)
set(KGP_WEB_PAGE_OUTPUTS "")
foreach(f ${KGP_WEB_PAGE_FILES})
  add_custom_command(OUTPUT "${KGP_WEB_DIR}/${f}"
                     COMMAND ${CMAKE_COMMAND} -E copy "${CMAKE_CURRENT_SOURCE_DIR}/${f}" "${KGP_WEB_DIR}/${f}"
                     DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${f}")
  list(APPEND KGP_WEB_PAGE_OUTPUTS "${KGP_WEB_DIR}/${f}")
endforeach()
add_custom_target(kgp-web-page ALL DEPENDS ${KGP_WEB_PAGE_OUTPUTS})
add_dependencies(kgp-web kgp-web-page)

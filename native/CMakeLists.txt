# Native shells. kgp (cli/) also builds with Emscripten to run under node for benchmarks and
# cross-platform checks.
add_subdirectory(cli)

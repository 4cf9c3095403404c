# The airframe compiler: compile pipeline (compiler/), its generated-code and
# report backend (backend/), and the `hamr` command-line tool (cli/).
add_subdirectory(compiler)
add_subdirectory(backend)
add_subdirectory(cli)

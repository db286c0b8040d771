# Bundled data: the demo session (a real foot-mounted walk, MIT, see demo/LICENSE-xio.md).
install(FILES demo/xio_short_walk.csv demo/LICENSE-xio.md DESTINATION share/passo/demo)

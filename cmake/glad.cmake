# glad is generated at build time by Debian's python3-glad (never committed). --reproducible keeps it
# offline; the interpreter is /usr/bin/python3, the one that has glad.
set(PAPRSEK_GLAD_DIR ${CMAKE_CURRENT_BINARY_DIR}/glad)
set(PAPRSEK_GLAD_INCLUDE ${PAPRSEK_GLAD_DIR}/include)
set(PAPRSEK_GLAD_SOURCES ${PAPRSEK_GLAD_DIR}/src/gl.c ${PAPRSEK_GLAD_DIR}/src/egl.c)
find_program(PAPRSEK_GLAD_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PAPRSEK_GLAD_PYTHON)
    set(PAPRSEK_GLAD_PYTHON ${Python3_EXECUTABLE})
endif()
add_custom_command(
    OUTPUT ${PAPRSEK_GLAD_SOURCES} ${PAPRSEK_GLAD_INCLUDE}/glad/gl.h ${PAPRSEK_GLAD_INCLUDE}/glad/egl.h
    COMMAND ${PAPRSEK_GLAD_PYTHON} -m glad --api "gl:core=4.5,egl=1.5" --out-path ${PAPRSEK_GLAD_DIR}
            --reproducible --quiet c --loader
    COMMENT "Generating the GL/EGL loader with glad")

# paprsek_embed(TARGET OUT_CPP NAME1 FILE1 [NAME2 FILE2 ...])
# Writes OUT_CPP, which defines paprsek::embedded::NAME as a std::string_view holding the file's
# bytes, so a run never depends on the working directory. Rebuilt when any file changes.
function(paprsek_embed target out_cpp)
    set(args ${ARGN})
    set(files "")
    set(pairs "")
    list(LENGTH args n)
    math(EXPR last "${n} - 1")
    foreach(i RANGE 0 ${last} 2)
        math(EXPR j "${i} + 1")
        list(GET args ${i} name)
        list(GET args ${j} file)
        list(APPEND files ${CMAKE_CURRENT_SOURCE_DIR}/${file})
        list(APPEND pairs "${name}=${CMAKE_CURRENT_SOURCE_DIR}/${file}")
    endforeach()
    # '|' separates the pairs: a ';' would split the command line.
    string(REPLACE ";" "|" pairs "${pairs}")
    add_custom_command(OUTPUT ${out_cpp}
        COMMAND ${CMAKE_COMMAND} -DOUT=${out_cpp} "-DPAIRS=${pairs}"
                -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
        DEPENDS ${files} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_files.cmake
        COMMENT "Embedding ${target}" VERBATIM)
endfunction()

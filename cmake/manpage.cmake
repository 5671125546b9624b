# The man page, from the executable's own help: help2man reads `paprsek --help` and
# `--version`, and each subcommand's --help goes in a COMMANDS section of its include file.
# cmake -DPAPRSEK=... -DHELP2MAN=... -DOUT=... -P manpage.cmake
set(include_file "${OUT}.include")
set(text "[NAME]\npaprsek \\- a real-time hybrid ray tracer (GL object-ID pass, CPU Whitted tracing)\n")
string(APPEND text "[COMMANDS]\n")
foreach(sub render view sweep bench report info generate)
    execute_process(COMMAND ${PAPRSEK} ${sub} --help OUTPUT_VARIABLE help RESULT_VARIABLE rc)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "paprsek ${sub} --help failed (${rc})")
    endif()
    string(REPLACE "\\" "\\\\" help "${help}")
    string(APPEND text ".SS ${sub}\n.nf\n${help}.fi\n")
endforeach()
string(APPEND text "[FILES]\n.TP\n.I share/paprsek/\nThe shipped scenes, textures and meshes, found beside the executable (bin/../share/paprsek); the environment variable PAPRSEK_ASSETS points elsewhere.\n")
file(WRITE "${include_file}" "${text}")
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
                        --include "${include_file}" --output "${OUT}" ${PAPRSEK}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man failed (${rc})")
endif()

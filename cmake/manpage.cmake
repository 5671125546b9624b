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
# The viewer's keys, as its H key shows them.
execute_process(COMMAND ${PAPRSEK} view --keys OUTPUT_VARIABLE keys RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "paprsek view --keys failed (${rc})")
endif()
string(APPEND text "[VIEWER KEYS]\nIn the window of\n.B paprsek view\n(H shows them there too):\n.nf\n${keys}.fi\n")
string(APPEND text "[EXIT STATUS]\n.TP\n.B 0\nDone.\n.TP\n.B 1\nBad input (a scene, model or texture file, an option's value) or a resource that failed (GL, a file to write); one line on stderr says which, file:line:column for a scene.\n.TP\n.B 2\nA command line that cannot be parsed (an unknown option, a number out of its range).\n.TP\n.B 3\nrender --compare found the image farther from the reference than --threshold, or view --leak-check found GL objects grown.\n")
string(APPEND text "[ENVIRONMENT]\n.TP\n.B PAPRSEK_ASSETS\nThe folder of the shipped scenes, textures and meshes, instead of share/paprsek beside the executable.\n.TP\n.B DISPLAY\nThe X display of paprsek view (xvfb-run gives one without a screen).\n")
string(APPEND text "[FILES]\n.TP\n.I share/paprsek/\nThe shipped scenes (scenes/scene1.json ... scene3.json, csg.json, glass.json), textures and meshes, found beside the executable (bin/../share/paprsek); the environment variable PAPRSEK_ASSETS points elsewhere.\n.TP\n.I render.png\nWhere paprsek render writes by default.\n")
string(APPEND text "[EXAMPLES]\n.nf\npaprsek render                                # the default scene, headless, to render.png\npaprsek render model.glb -o model.png -v      # a model file as the scene; -v: the camera and bounds used\npaprsek render model.obj --camera auto        # framed from its bounds, whatever its camera\npaprsek render scene.json --size 1920x1080 --primary trace --frames 10\npaprsek view scene.json                       # the windowed demo (H: keys)\nxvfb-run -a paprsek view --frames 100 --screenshot shot.png\npaprsek sweep scene.json -o sweep/            # accuracy against speed\npaprsek bench --json bench.json --plot bench.png\npaprsek info                                  # GL backends, SIMD targets, model formats\n.fi\n")
file(WRITE "${include_file}" "${text}")
execute_process(COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
                        --include "${include_file}" --output "${OUT}" ${PAPRSEK}
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "help2man failed (${rc})")
endif()

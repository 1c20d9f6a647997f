# The plot scripts' own checks. Debian's interpreter carries python3-matplotlib; a python3
# earlier on PATH may not.
foreach(script plot_run plot_compare plot_study plot_flow2d)
  add_test(NAME ${script}_self_test
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/plot/${script}.py --self-test)
endforeach()
add_test(NAME plot_installed_executable_finds_its_scripts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/installed_plot_test.sh ${PROJECT_BINARY_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/installed ${PROJECT_SOURCE_DIR})
set_tests_properties(plot_installed_executable_finds_its_scripts PROPERTIES TIMEOUT 300)
# The study's error against a reference it does not run itself (docs/flow2d.md).
add_test(NAME layer_errors_self_test
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/study/layer_errors.py --self-test)

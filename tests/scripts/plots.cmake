# CTest registrations of the Python script tests (tests/scripts/): plots, plot_forward_sweep, docs,
# doc_claims, player, figure_text.
add_test(NAME plots COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_plots.py)
set_tests_properties(plots PROPERTIES
  ENVIRONMENT "JUMPSIM_BIN=$<TARGET_FILE:jumpsim>"
  LABELS plots
  TIMEOUT 300)
# The documentation against the code (README size and links, docs/config.md, generated blocks,
# data/*.csv, docs/figures/MANIFEST) and the jump.html player in headless chromium.
add_test(NAME docs COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_docs.py)
set_tests_properties(docs PROPERTIES
  ENVIRONMENT "JUMPSIM_BIN=$<TARGET_FILE:jumpsim>"
  LABELS plots
  TIMEOUT 900)
# The claims mechanism of scripts/doc_claims.py (the numbers the docs' prose quotes) on tampered docs.
add_test(NAME doc_claims COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_doc_claims.py)
set_tests_properties(doc_claims PROPERTIES
  ENVIRONMENT "JUMPSIM_BIN=$<TARGET_FILE:jumpsim>"
  LABELS plots
  TIMEOUT 300)
add_test(NAME player COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_player.py)
set_tests_properties(player PROPERTIES
  ENVIRONMENT "JUMPSIM_BIN=$<TARGET_FILE:jumpsim>"
  LABELS plots
  SKIP_RETURN_CODE 77
  TIMEOUT 600)
# What the figures say: event legends, units in titles, the slice of a sweep's grid (issue 27).
add_test(NAME figure_text COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_figure_text.py)
set_tests_properties(figure_text PROPERTIES
  ENVIRONMENT "JUMPSIM_BIN=$<TARGET_FILE:jumpsim>"
  LABELS plots
  SKIP_RETURN_CODE 77
  TIMEOUT 300)
# The forward jump's Fig. 11 (scripts/plot_forward_sweep.py) from a real small sweep of
# configs/forward.yaml.
add_test(NAME plot_forward_sweep
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/scripts/test_plot_forward_sweep.py)
set_tests_properties(plot_forward_sweep PROPERTIES
  ENVIRONMENT "JUMPSIM_BIN=$<TARGET_FILE:jumpsim>"
  LABELS plots
  SKIP_RETURN_CODE 77
  TIMEOUT 300)

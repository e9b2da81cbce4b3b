# rr_plot: report figures (pixel mapping, SVG/PDF structure, statistics, spec errors, sets)
if(TARGET rr_plot)
  rr_add_test(NAME test_plot SOURCES test_plot.c LIBS rr_plot rr_scene LABELS plot unit TIMEOUT 120)
  # sweep figures: the filled map and its contour, results.csv read back, the figure list
  rr_add_test(NAME test_plot_sweep SOURCES test_plot_sweep.c LIBS rr_plot LABELS plot sweep unit
              TIMEOUT 120)
  if(TARGET rollreplay)
    rr_add_test(NAME test_plot_cli SOURCES test_plot_cli.c LIBS rr_plot LABELS plot cli
                TIMEOUT 120)
    add_dependencies(test_plot_cli rollreplay) # the test runs the program
  endif()
endif()

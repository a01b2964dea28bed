# plot: figures (cairo).
# Headers in this folder are private to it; what crosses folders is in include/imufreq/.
stage_plot = static_library('stage_plot',
  files(
    'plot.c',
    'plot_aero.c',
    'plot_analysis.c',
    'plot_compare.c',
    'plot_figures.c',
  ),
  include_directories: [inc, stage_core_inc, include_directories('.')],
  dependencies: lib_deps,
  c_args: lib_c_args,
  pic: true,
  install: false)
stage_libs += stage_plot
stage_incs += include_directories('.')

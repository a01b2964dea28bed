# compare: measured frequency against theory.
# Headers in this folder are private to it; what crosses folders is in include/imufreq/.
stage_compare = static_library('stage_compare',
  files(
    'compare.c',
    'compare_pick.c',
    'compare_report.c',
    'compare_run.c',
  ),
  include_directories: [inc, stage_core_inc, include_directories('.')],
  dependencies: lib_deps,
  c_args: lib_c_args,
  pic: true,
  install: false)
stage_libs += stage_compare
stage_incs += include_directories('.')

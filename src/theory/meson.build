# theory: short-period theory along a trajectory; trajectory files; the point-mass flight.
# Headers in this folder are private to it; what crosses folders is in include/imufreq/.
stage_theory = static_library('stage_theory',
  files(
    'pointmass.c',
    'theory.c',
    'theory_run.c',
    'trajectory.c',
    'trajectory_check.c',
  ),
  include_directories: [inc, stage_core_inc, include_directories('.')],
  dependencies: lib_deps,
  c_args: lib_c_args,
  pic: true,
  install: false)
stage_libs += stage_theory
stage_incs += include_directories('.')

# sim: the 6-DOF simulator and its IMU sensor model.
# Headers in this folder are private to it; what crosses folders is in include/imufreq/.
stage_sim = static_library('stage_sim',
  files(
    'sim.c',
    'sim_rocket.c',
    'sim_sensor.c',
    'simulate_run.c',
    'vehicle.c',
  ),
  include_directories: [inc, stage_core_inc, include_directories('.')],
  dependencies: lib_deps,
  c_args: lib_c_args,
  pic: true,
  install: false)
stage_libs += stage_sim
stage_incs += include_directories('.')

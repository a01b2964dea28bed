# libimufreq: one line per module source.
lib_sources = files(
  'error.c',
  'outfile.c',
  'series.c',
  'json_internal.c',
)
# Each block below belongs to one module group; add lines inside your own block.
# -- ingest: csv, log dispatch, events
lib_sources += files('log.c', 'log_csv.c', 'logstats.c', 'events.c')

# -- ingest: binary formats, writers
lib_sources += files(
  'imfb.c',
  'layout.c',
  'log_bin.c',
  'logwrite.c',
  'readall.c',
)

# -- theory: rocket file, atmosphere, thrust curves, trajectories, point mass
lib_sources += files(
  'atmosphere.c',
  'eng.c',
  'pointmass.c',
  'rocket.c',
  'rocket_geometry.c',
  'theory.c',
  'trajectory.c',
)

# -- aero
lib_sources += files('aero.c', 'aero_json.c')

# -- simulate
lib_sources += files(
  'sim.c',
  'sim_rocket.c',
  'sim_sensor.c',
  'sim_truth.c',
)

# -- spectral: stft, peak, track, fit
lib_sources += files('stft.c', 'peak.c', 'track.c', 'dampfit.c')

# -- analyze: prepare, estimate, report
lib_sources += files('prepare.c', 'estimate.c', 'report.c', 'analyze.c', 'analyze_run.c',
                     'analyze_window.c',
                     'report_analyze.c', 'mem.c', 'median.c')

# -- plot, compare
lib_sources += files(
  'plot.c',
  'plot_figures.c',
  'plot_analysis.c',
  'compare.c',
)
# fontconfig (already pulled in by cairo) only so that imufreq_plot_release_caches() can
# call FcFini() for leak checkers.
fontconfig_dep = dependency('fontconfig', required: false)
if cairo_dep.found() and fontconfig_dep.found()
  cairo_dep = declare_dependency(dependencies: [cairo_dep, fontconfig_dep],
    compile_args: '-DIMUFREQ_HAVE_FONTCONFIG=1')
endif


libimufreq = library('imufreq', lib_sources,
  include_directories: inc,
  dependencies: [fftw_dep, gsl_dep, cjson_dep, csv_dep, nettle_dep, m_dep, cairo_dep],
  version: meson.project_version(),
  install: true)

imufreq_dep = declare_dependency(link_with: libimufreq,
  include_directories: inc,
  dependencies: [fftw_dep, gsl_dep, cjson_dep, csv_dep, nettle_dep, m_dep, cairo_dep])

install_subdir('../include/imufreq', install_dir: get_option('includedir'))

pkg = import('pkgconfig')
pkg.generate(libimufreq,
  name: 'imufreq',
  description: 'Pitching frequency of sounding rockets from IMU logs',
  subdirs: '.')

# The CLI: one line per subcommand file.
cli_sources = files(
  'cli/main.c',
  'cli/commands.c',
  'cli/util.c',
)
# -- ingest
cli_sources += files('cli/logopts.c', 'cli/cmd_inspect.c')

# -- binary
cli_sources += files(
  'cli/cmd_convert.c',
)

# -- theory
cli_sources += files(
  'cli/cmd_theory.c',
)

# -- aero
cli_sources += files('cli/cmd_aero.c')

# -- simulate
cli_sources += files('cli/cmd_simulate.c')

# -- analyze
cli_sources += files('cli/cmd_analyze.c')

# -- compare
cli_sources += files('cli/cmd_compare.c')


imufreq_exe = executable('imufreq', cli_sources,
  dependencies: imufreq_dep,
  install: true)

# piglit under litgl against Mesa's own result (suite 'piglit').
#
# tests/piglit/selection.py defines the selection from piglit's profile;
# run.py runs it on surfaceless EGL with and without LD_PRELOAD=liblitgl.so
# and fails on every test that passes on Mesa and not under litgl, and on
# every lighting test litgl did not light.  Here the quick selection (the
# lighting tests and a sample); `tools/dev piglit` runs all of it.  Mesa's
# results are cached in the build folder by piglit and Mesa version.

test('piglit-quick', python,
  args: [files('run.py'), '--quick', '--lib', litgl_lib,
         '--cache', meson.project_build_root() / 'piglit-cache',
         '--out', meson.current_build_dir() / 'quick',
         '--jobs', '2', '--timeout', '120'],
  suite: 'piglit',
  timeout: 600,
  is_parallel: false,
  # Early, after threads-tsan: meson starts a test that is not parallel
  # only when every running one has ended, so met later it held the pass
  # back until the long test then running (compile-probe) ended.
  priority: 95,
)

# The selection's rules against piglit's profile (no piglit run).
test('piglit-selection', python, args: [files('check_selection.py')], suite: 'piglit', timeout: 60)

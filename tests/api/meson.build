# tests/api: the generated API.
#
# Needs (from the top-level meson.build) python and cc; from src/api
# gl_registry and api_exports_txt, and from src/meson.build litgl_lib.
# Either test is skipped at configure time while what it needs is missing.

api_test_registry = (is_variable('gl_registry') ? gl_registry
  : files('/usr/share/khronos-api/gl.xml'))
gen_api_py = files('../../tools/gen_api.py')

# The generator on its own: run into a temporary directory, output checked,
# compiled with warnings as errors, and a small program run against it.
test('gen_api', python,
  args: [
    files('test_gen_api.py'),
    '--gen-api', gen_api_py,
    '--registry', api_test_registry,
    '--handled', files('../../src/api/handled.txt'),
  ] + (is_variable('cc') ? ['--cc=' + ' '.join(cc.cmd_array())] : []),
  # Python and the compiler alone, nothing of the build: the sanitizer pass
  # of tools/dev test leaves it out (--no-suite build-independent).
  suite: ['unit', 'build-independent'],
  # The output for GL 4.6 and the backend's extensions is compiled twice.
  timeout: 600,
)

# The library: every GL 1.0-1.5 command, every listed extension command and
# everything in exports.txt is exported.
if is_variable('litgl_lib')
  exports_args = [
    files('check_exports.py'),
    '--lib', litgl_lib,
    '--registry', api_test_registry,
    '--gen-api', gen_api_py,
  ]
  if is_variable('api_exports_txt')
    exports_args += ['--exports', api_exports_txt]
  endif
  test('exports', python, args: exports_args, suite: 'api')
endif

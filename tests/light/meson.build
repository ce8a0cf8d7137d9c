# Unit tests of src/light: plain C programs, non-zero exit on failure.
# test_sweep honours LITGL_SEED (default seed printed in its output).
light_tests = [
  'test_defaults',
  'test_terms',
  'test_extremes',
  'test_nonfinite',
  'test_sweep',
  'test_plan',
  'test_isa',
  'test_fast',
  'test_range',
  'test_phong',
  'test_plan_update',
  'test_packed',
]

foreach t : light_tests
  exe = executable(t, t + '.c', dependencies: light_dep)
  test(t, exe, suite: 'unit', timeout: 120)
endforeach

# LITGL_ISA caps the kernels' instruction set (found untested by the
# mutation pass); "bogus" caps nothing.
test_isa_env = executable('test_isa_env', 'test_isa_env.c', dependencies: light_dep)
foreach cap : [['sse2', 'sse2'], ['avx2', 'avx2'], ['avx512', 'avx512'], ['bogus', 'none']]
  test('test_isa_env-' + cap[0], test_isa_env, args: [cap[1]], env: {'LITGL_ISA': cap[0]}, suite: 'unit')
endforeach

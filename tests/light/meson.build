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
]

foreach t : light_tests
  exe = executable(t, t + '.c', dependencies: light_dep)
  test(t, exe, suite: 'unit', timeout: 120)
endforeach

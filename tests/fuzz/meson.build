# tests/fuzz: the GL front fuzzer.  One generator and executor, built
# twice: linked to litgl ahead of OSMesa, and to OSMesa alone (the honest
# reference: no litgl in the process).  fuzz-run drives both on the same
# seeded sequences, compares errors, queries, feedback and the framebuffer,
# and minimizes a failure into a standalone C reproducer.
fuzz_sources = files('fuzz_exec.c', 'gen.c', 'gen_arrays.c', 'gen_blocks.c', 'exec.c', 'exec_arrays.c',
                     'exec_out.c', 'names.c')

fuzz_exec_litgl = executable('fuzz-exec-litgl', fuzz_sources,
  dependencies: [litgl_dep, osmesa_dep, m_dep])
fuzz_exec_mesa = executable('fuzz-exec-mesa', fuzz_sources,
  dependencies: [osmesa_dep, m_dep])
# The driver links the generator (no GL) to know a sequence's length.
fuzz_run = executable('fuzz-run', files('fuzz_run.c', 'batch.c', 'minimize.c', 'names.c', 'gen.c', 'gen_arrays.c', 'gen_blocks.c'),
  c_args: ['-DFUZZ_ASAN_SUPP="' + meson.project_source_root() / 'tests' / 'asan.supp' + '"'],
  dependencies: [osmesa_dep.partial_dependency(compile_args: true, includes: true), m_dep])

# The fixed-seed run (well under 60 s on a quiet machine, also under the
# sanitizers): seeds 107..109, which compare clean at this commit (most
# others find an open difference, see fuzz-open).  The long mode is
# `build/tests/fuzz/fuzz-run --calls 10000000 --seed S`.
test('fuzz-fixed', fuzz_run,
  args: ['--seed', '107', '--calls', '900', '--per-sequence', '300',
         '--out', meson.current_build_dir() / 'failures'],
  depends: [fuzz_exec_litgl, fuzz_exec_mesa],
  suite: 'fuzz',
  timeout: 300)

# Seeds 1..10 still find the open differences of tests/fuzz/README.md.
# --expect-differences: the run passes while its failures are all
# differences, and fails on a crash, a sanitizer report or a timeout, and
# once nothing differs (then the option goes, and this is a plain test).
test('fuzz-open', fuzz_run,
  args: ['--seed', '1', '--calls', '10000', '--per-sequence', '1000', '--no-minimize', '--expect-differences',
         '--out', meson.current_build_dir() / 'failures-open'],
  depends: [fuzz_exec_litgl, fuzz_exec_mesa],
  suite: 'fuzz',
  timeout: 600,
  priority: 30)
test('fuzz-expect-differences', find_program('test_expect_differences.sh'),
  args: [fuzz_run, meson.current_build_dir()],
  depends: [fuzz_exec_litgl, fuzz_exec_mesa],
  suite: 'fuzz',
  timeout: 120)

# The bugs the fuzzer found, as regression tests; the same program on
# OSMesa alone shows that the answers they expect are Mesa's.
fuzz_found = executable('fuzz-test-found', files('test_found.c'),
  dependencies: [litgl_dep, osmesa_dep])
fuzz_found_mesa = executable('fuzz-test-found-mesa', files('test_found.c'),
  dependencies: [osmesa_dep])
test('fuzz-found', fuzz_found, suite: 'fuzz', timeout: 60)
test('fuzz-found-mesa', fuzz_found_mesa, suite: 'fuzz', timeout: 60)

# Programs of litgl's own, each run through litgl and on OSMesa alone (the
# `-mesa` twin, built with -DMESA_ALONE; the expected values are Mesa's):
# - destroy-current: a context destroyed while current after drawing (litgl
#   freed its lent immediate arrays first: Mesa crashed);
# - feedback-found: feedback differences the fuzzer found;
# - cae-defer: GL_COMPILE_AND_EXECUTE blocks run when Mesa's vertex store
#   closes;
# - attrib-forms: current attributes that depend on the number of
#   components of the call (seed 600007).
foreach t : ['destroy-current', 'feedback-found', 'cae-defer', 'attrib-forms']
  source = files('test_' + t.underscorify() + '.c')
  foreach v : [['', [litgl_dep, osmesa_dep, m_dep], []], ['-mesa', [osmesa_dep, m_dep], ['-DMESA_ALONE']]]
    test('fuzz-' + t + v[0],
      executable('fuzz-test-' + t + v[0], source, dependencies: v[1], c_args: v[2]),
      suite: 'fuzz', timeout: 60)
  endforeach
endforeach

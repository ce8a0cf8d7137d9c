# Test order: meson starts tests by descending `priority`, then in the
# order they are defined.  The long tests (a minute or more of one core:
# compile-probe, conformance-quick, compile-probe-gaps, setters, parity,
# demo-parity) carry a priority of their own so that they start first and
# the short ones fill the other core to the end; left in definition order,
# a long test that starts late runs alone at the end of the pass.  The
# ThreadSanitizer test, not parallel, goes first of all, and piglit-quick,
# not parallel either, second: meson lets every running test finish
# before one that is not parallel.  fuzz-open (about
# a minute), defined last, ended both passes alone before it had one.
subdir('light')
subdir('gl')
subdir('api')
subdir('tools')
subdir('demo')
subdir('preload')
subdir('install')
subdir('mutation')
subdir('piglit')
subdir('refine')
subdir('fuzz')
subdir('sanitizer')

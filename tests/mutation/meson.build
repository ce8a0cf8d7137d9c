# The mutation pass (tests/mutation/run.py) is long and is not part of
# `meson test`; only its operators are checked here, on a built-in snippet.
test('mutation-self-check', python, args: [files('run.py'), '--self-check'], suite: 'mutation', timeout: 60)

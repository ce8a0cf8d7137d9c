# src/api: the generated part of litgl's entry points.
#
# tools/gen_api.py reads the Khronos registry and handled.txt and writes the
# dispatch into this folder of the build directory; nobody edits its output.
#
# For the library (src/meson.build, after subdir('api')):
#   sources:             api_gen_sources   (gl_table.c, api_entry.c, dlist_gen.c, gl_sizes.c)
#                        api_gen_headers   (so every user waits for them)
#   include_directories: api_gen_inc       (finds "gl_table.h", "gl_sizes.h";
#                        a target that lists api_gen_headers among its sources
#                        gets this directory automatically)
#   api_entry.c and dlist_gen.c include "api/entry.h", so the library needs
#   src/ and its rooms on its include path (src/meson.build).
#   link_args: -Wl,-Bsymbolic-functions (an alias of a handled command calls
#   litgl's own entry point, and must bind inside litgl).
# api_exports_txt lists every GL command litgl must export (tests/api).

# Debian's khronos-api package; a vendored copy could be pointed at here.
gl_registry = files('/usr/share/khronos-api/gl.xml')

api_gen = custom_target('api_gen',
  input: [
    files('../../tools/gen_api.py'),
    gl_registry,
    files('handled.txt'),
    files('backend_extensions.txt'), # read from handled.txt's folder
  ],
  output: [
    'gl_table.h',
    'gl_table.c',
    'api_gen.h',
    'api_entry.c',
    'dlist_gen.c',
    'gl_sizes.h',
    'gl_sizes.c',
    'exports.txt',
  ],
  command: [
    python, '@INPUT0@',
    '--registry', '@INPUT1@',
    '--handled', '@INPUT2@',
    '--outdir', '@OUTDIR@',
  ],
)

api_gen_headers = [api_gen[0], api_gen[2], api_gen[5]]
api_gen_sources = [api_gen[1], api_gen[3], api_gen[4], api_gen[6]]
api_exports_txt = api_gen[7]
api_gen_inc = include_directories('.')

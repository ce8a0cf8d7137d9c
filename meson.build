project('litgl', ['c', 'cpp'],
  version: '0.1.0',
  license: 'MIT',
  meson_version: '>= 1.0',
  default_options: [
    'c_std=c11',
    'cpp_std=c++17',
    'warning_level=2',
    'werror=true',
    'buildtype=debugoptimized',
  ])

cc = meson.get_compiler('c')
m_dep = cc.find_library('m')
dl_dep = cc.find_library('dl')
thread_dep = dependency('threads')
osmesa_dep = dependency('osmesa')
oiio_dep = dependency('OpenImageIO')
python = import('python').find_installation('python3')

# The shared reference data lives beside the checkout (never copied in).
shared_data = meson.project_source_root() / '..' / 'shared' / 'data'

inc_public = include_directories('include')

# Installed tools find liblitgl (and litgl-compare its helper) relative to
# themselves, so a staged or moved install works as one in its prefix.
litgl_up_from_bin = ''
foreach _ : get_option('bindir').split('/')
  litgl_up_from_bin += '../'
endforeach
litgl_bin_to = {}
foreach d : ['libdir', 'libexecdir']
  relative = not get_option(d).startswith('/') and not get_option('bindir').startswith('/')
  litgl_bin_to += {d: relative ? litgl_up_from_bin + get_option(d) : get_option('prefix') / get_option(d)}
endforeach
litgl_install_rpath = litgl_bin_to['libdir'].startswith('/') ? litgl_bin_to['libdir'] : '$ORIGIN/' + litgl_bin_to['libdir']
# The sanitizer build (build-asan) also checks float-to-integer conversions,
# which -fsanitize=undefined leaves out: the fuzzer (tests/fuzz) sends
# NaN, Inf and huge values through every conversion in litgl.
if get_option('b_sanitize').contains('undefined')
  add_project_arguments('-fsanitize=float-cast-overflow', language: ['c', 'cpp'])
  add_project_link_arguments('-fsanitize=float-cast-overflow', language: ['c', 'cpp'])
endif
# Sanitizer builds keep line tables only (-g1, after the buildtype's -g): a
# report's stack needs no more, and full debug information made the
# sanitized SIMD kernels and generated entry points compile about a third
# slower (kernel_isa.c for AVX2 under ASan/UBSan 80 s -> 56 s, api_entry.c
# 68 s -> 44 s, one at a time on this 2-core machine).
if get_option('b_sanitize') != 'none'
  add_project_arguments('-g1', language: ['c', 'cpp'])
endif

subdir('src/light')
subdir('src/refine')
subdir('src')
subdir('tools')
subdir('packaging')
subdir('conformance')
subdir('man')
subdir('tests')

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

# The sanitizer build (build-asan) also checks float-to-integer conversions,
# which -fsanitize=undefined leaves out: the fuzzer (tests/fuzz) sends
# NaN, Inf and huge values through every conversion in litgl.
if get_option('b_sanitize').contains('undefined')
  add_project_arguments('-fsanitize=float-cast-overflow', language: ['c', 'cpp'])
  add_project_link_arguments('-fsanitize=float-cast-overflow', language: ['c', 'cpp'])
endif

subdir('src/light')
subdir('src')
subdir('tools')
subdir('conformance')
subdir('tests')

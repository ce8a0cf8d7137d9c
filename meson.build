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

subdir('src/light')
subdir('src/refine')
subdir('src')
subdir('tools')
subdir('conformance')
subdir('tests')

# SPDX-License-Identifier: GPL-3.0-or-later
# A project outside the gaitdyn tree that uses the installed library:
#   cmake -S examples/consumer -B /tmp/c -DCMAKE_PREFIX_PATH=<gaitdyn prefix>
cmake_minimum_required(VERSION 3.20)
project(gaitdyn_consumer LANGUAGES C)
find_package(gaitdyn 0.1 REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE gaitdyn::gaitdyn m)
add_executable(consumer_static main.c)
target_link_libraries(consumer_static PRIVATE gaitdyn::static)
add_executable(consumer_report report.c)
target_link_libraries(consumer_report PRIVATE gaitdyn::report)

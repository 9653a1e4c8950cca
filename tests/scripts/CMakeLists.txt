# The post-processing scripts of scripts/ (docs/plots.md), run as a person would on a small
# real run: the coarse flat flume, 0.1 s simulated (six part files, in-run gauges).
#
# check_output.py runs each command, checks its exit code and output, and checks the image:
# a PNG with the expected size and enough "ink" (pixels off the background colour). The
# thresholds come from measurements of what an image without data shows:
# - plots: empty matplotlib axes with labels and grid are 17-22 kB and 0.032 ink; the
#   scripts' plots with curves are 43-84 kB and 0.06-0.073 ink. Required: 30 kB, 0.045.
# - render, 600x300: the view is the flume widened to round axis labels, x -0.25 to 1.5 m
#   over 505 px (289 px/m), so the fluid (1.3 m x 0.05 m) covers ~5,400 px = 3 % of the
#   image. Measured: the run's last part 0.111; the same part without its fluid (walls only,
#   `surge post vtk --only-type bound`, with the axes and labels) 0.079. Required: 0.09,
#   which a picture that lost the fluid fails.

set(SURGE_SCRIPTS_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python with Debian's python3-matplotlib and python3-numpy, for scripts/plot_*.py")
set(scripts ${PROJECT_SOURCE_DIR}/scripts)
set(check ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_output.py)
set(run ${CMAKE_CURRENT_BINARY_DIR}/small_run)
set(out ${CMAKE_CURRENT_BINARY_DIR}/out)
file(MAKE_DIRECTORY ${out})

# Fixture: gencase (replaces the folder), then the run.
add_test(NAME scripts.small_run.gencase
         COMMAND $<TARGET_FILE:surge> gencase ${PROJECT_SOURCE_DIR}/examples/flat_flume2d_coarse.xml
                 ${run} --quiet)
set_tests_properties(scripts.small_run.gencase PROPERTIES FIXTURES_SETUP scripts_case)
add_test(NAME scripts.small_run.run
         COMMAND $<TARGET_FILE:surge> run ${run} --tmax 0.1 --threads 2)
set_tests_properties(scripts.small_run.run PROPERTIES
  FIXTURES_REQUIRED scripts_case FIXTURES_SETUP scripts_run TIMEOUT 600)

# plot_gauge.py: the in-run gauge against theory, written as PNG and PDF (-o without suffix).
# The theory's constants for H = 0.025 m, h = 0.05 m, by hand (docs/design.md §3):
# k = sqrt(3H/(4h³)) = sqrt(150) = 12.247 1/m, c = sqrt(9.81·0.075) = 0.85776 m/s, and
# sech²(kct) = 1/2 at kct = acosh(√2) = 0.88137, so t = 0.88137/10.5053 = 0.08390 s.
add_test(NAME scripts.plot_gauge.theory
         COMMAND ${check} --png ${out}/gauge_x0.6.png --file ${out}/gauge_x0.6.pdf
                 --min-bytes 30000 --min-ink 0.045
                 --stdout-has "SPH x0.6 swlz: peak eta ="
                 --stdout-has "k = 12.25 1/m, c = 0.8578 m/s, eta = H/2 at t = "
                 --stdout-has "0.0839 s"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/plot_gauge.py ${run}/out/gauges/x0.6.csv
                 --theory 0.025,0.05 --title "x = 0.6 m" -o ${out}/gauge_x0.6)
set_tests_properties(scripts.plot_gauge.theory PROPERTIES FIXTURES_REQUIRED scripts_run)

# A column the file lacks: exit code 2, one line naming the file, the column and the choices.
add_test(NAME scripts.plot_gauge.missing_column
         COMMAND ${check} --rc 2 --stderr-has "x0.6.csv: no column 'eta [m]'"
                 --stderr-has "available: 'time [s]', 'swlx [m]', 'swly [m]', 'swlz [m]'"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/plot_gauge.py ${run}/out/gauges/x0.6.csv
                 --sim-col "eta [m]" -o ${out}/never)
set_tests_properties(scripts.plot_gauge.missing_column PROPERTIES FIXTURES_REQUIRED scripts_run)

# plot_displacement.py: two boulders at two scales; several scales switch --scaled on.
add_test(NAME scripts.plot_displacement.two_scales
         COMMAND ${check} --png ${out}/displacement.png --min-bytes 30000 --min-ink 0.045
                 --stdout-has "B111, scale 1: 3 points, displacement_over_S [m] 0.041 to 0.152"
                 --stdout-has "B112, scale 20: 3 points, displacement_over_S [m] 0.057 to 0.215"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/plot_displacement.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/results.csv -o ${out}/displacement.png)

# study_report.py: the results page of a campaign, on hand-made tables whose every check
# has a known outcome (test_study_report.py).
add_test(NAME scripts.study_report.checks
         COMMAND ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_study_report.py -v)

# render_particles.sh: the last part file (t = 0.1 s) of the fixture's run.
add_test(NAME scripts.render_particles.last
         COMMAND ${check} --png ${out}/particles.png --size 600x300 --min-bytes 5000 --min-ink 0.09
                 --stdout-has "rendered t = 0.100" --stdout-has "2-D x-z view"
                 --stdout-has "running under pvbatch"
                 -- ${scripts}/render_particles.sh ${run}/out/parts.pvd --size 600x300
                 -o ${out}/particles.png)
# The same through `surge post vtk` on a case with a floating body (examples/
# floating_box2d_coarse.xml, 0.05 s): the re-written particle series and the body's .vtp
# series, as ParaView shows them. The picture with the body has 0.322 ink, without it 0.320
# (the box covers its own grey particles), so ink only checks that the particles are drawn
# (0.09, as above); the script's line naming the body's six faces at the part's time checks
# that the body file was read and drawn.
set(bodyrun ${CMAKE_CURRENT_BINARY_DIR}/body_run)
add_test(NAME scripts.body_run.gencase
         COMMAND $<TARGET_FILE:surge> gencase ${PROJECT_SOURCE_DIR}/examples/floating_box2d_coarse.xml
                 ${bodyrun} --quiet)
add_test(NAME scripts.body_run.run
         COMMAND $<TARGET_FILE:surge> run ${bodyrun} --tmax 0.05 --no-vtk --threads 2)
add_test(NAME scripts.body_run.vtk COMMAND $<TARGET_FILE:surge> post vtk ${bodyrun})
set_tests_properties(scripts.body_run.gencase PROPERTIES FIXTURES_SETUP scripts_body_case)
set_tests_properties(scripts.body_run.run PROPERTIES FIXTURES_REQUIRED scripts_body_case
  FIXTURES_SETUP scripts_body_run TIMEOUT 600)
set_tests_properties(scripts.body_run.vtk PROPERTIES FIXTURES_REQUIRED scripts_body_run
  FIXTURES_SETUP scripts_body_vtk)
add_test(NAME scripts.render_particles.bodies
         COMMAND ${check} --png ${out}/body.png --size 600x300 --min-bytes 5000 --min-ink 0.09
                 --stdout-has "running under pvbatch" --stdout-has "rendered t = 0.050"
                 --stdout-has "body surface: 6 faces from ${bodyrun}/post/vtk/bodies_0005.vtp at t = 0.050"
                 -- ${scripts}/render_particles.sh ${bodyrun}/post/vtk/parts.pvd
                 --bodies ${bodyrun}/post/vtk/bodies.pvd --size 600x300 -o ${out}/body.png)
set_tests_properties(scripts.render_particles.bodies PROPERTIES FIXTURES_REQUIRED scripts_body_vtk
  RESOURCE_LOCK xvfb)

add_test(NAME scripts.render_particles.missing_field
         COMMAND ${check} --rc 2 --stderr-has "no point array 'Speed'; available: 'Vel'"
                 -- ${scripts}/render_particles.sh ${run}/out/parts.pvd --field Speed
                 -o ${out}/never.png)
set_tests_properties(scripts.render_particles.last scripts.render_particles.missing_field
  PROPERTIES FIXTURES_REQUIRED scripts_run
  RESOURCE_LOCK xvfb)  # xvfb-run -a can pick the same display when started at once

# Zoom (issue 15): --box shows a region, with axes in metres; a box outside the particles,
# or with the wrong count of numbers, is exit code 2 with one line saying what was expected.
# The 0.4 m x 0.1 m box in front of the piston (face at x = 0.1 m) is half water, 0.05 m
# deep: measured ink 0.244. The walls alone in that region (the same box down to z = -0.01
# to take the bed's top row, from `surge post vtk --only-type bound`) give 0.089 with the
# axes and labels, so 0.15 fails a picture that lost the fluid.
add_test(NAME scripts.render_particles.box
         COMMAND ${check} --png ${out}/box.png --size 600x300 --min-bytes 5000 --min-ink 0.15
                 --stdout-has "view: x 0.1 to 0.5, z 0 to 0.1 m"
                 -- ${scripts}/render_particles.sh ${run}/out/parts.pvd --box 0.1,0,0.5,0.1
                 --size 600x300 -o ${out}/box.png)
add_test(NAME scripts.render_particles.box_outside
         COMMAND ${check} --rc 2 --stderr-has "--box '5,0,6,1': outside the particles, which span x "
                 -- ${scripts}/render_particles.sh ${run}/out/parts.pvd --box 5,0,6,1 -o ${out}/never.png)
add_test(NAME scripts.render_particles.box_malformed
         COMMAND ${check} --rc 2 --stderr-has "--box '1,2,3': expected 4 numbers (2-D: xmin,zmin,xmax,zmax) or 6"
                 -- ${scripts}/render_particles.sh ${run}/out/parts.pvd --box 1,2,3 -o ${out}/never.png)
set_tests_properties(scripts.render_particles.box scripts.render_particles.box_outside
  scripts.render_particles.box_malformed PROPERTIES FIXTURES_REQUIRED scripts_run RESOURCE_LOCK xvfb)
# --around-mk on the floating box (mkbound 50: absolute mk 61) of the body run; an mk
# without particles names the floating mks there are. Measured ink 0.102; the body alone
# (its particles and surface, `surge post vtk --only-type floating`) 0.068: required 0.085.
add_test(NAME scripts.render_particles.around_mk
         COMMAND ${check} --png ${out}/around.png --size 600x300 --min-bytes 5000 --min-ink 0.085
                 --stdout-has "view: x " --stdout-has "body surface: 6 faces"
                 -- ${scripts}/render_particles.sh ${bodyrun}/post/vtk/parts.pvd
                 --bodies ${bodyrun}/post/vtk/bodies.pvd --around-mk 61 --size 600x300 -o ${out}/around.png)
add_test(NAME scripts.render_particles.around_missing_mk
         COMMAND ${check} --rc 2 --stderr-has "--around-mk 7: no particle has that mk (floating bodies' mks: 61)"
                 -- ${scripts}/render_particles.sh ${bodyrun}/post/vtk/parts.pvd --around-mk 7 -o ${out}/never.png)
set_tests_properties(scripts.render_particles.around_mk scripts.render_particles.around_missing_mk
  PROPERTIES FIXTURES_REQUIRED scripts_body_vtk RESOURCE_LOCK xvfb)

# plot_floating.py: the body run's box (named "box" in its XML, mkbound 50).
add_test(NAME scripts.plot_floating.body_run
         COMMAND ${check} --png ${out}/floating.png --min-bytes 30000 --min-ink 0.045
                 --stdout-has "box (mkbound 50): dx = " --stdout-has "final speed"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/plot_floating.py ${bodyrun}/out/floating.csv
                 -o ${out}/floating.png)
add_test(NAME scripts.plot_floating.unknown_body
         COMMAND ${check} --rc 2 --stderr-has "--body B111: no such body in ${bodyrun}/out/floating.csv; present: box (mkbound 50)"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/plot_floating.py ${bodyrun}/out/floating.csv
                 --body B111 -o ${out}/never)
set_tests_properties(scripts.plot_floating.body_run scripts.plot_floating.unknown_body
  PROPERTIES FIXTURES_REQUIRED scripts_body_run)
# A floating.csv with a header and no body rows.
file(WRITE ${out}/no_bodies.csv "time [s],mk,mkbound,mass [kg/m],cx [m],cy [m],cz [m],vx [m/s],vy [m/s],vz [m/s],qw,qx,qy,qz\n")
add_test(NAME scripts.plot_floating.no_bodies
         COMMAND ${check} --rc 2 --stderr-has "no_bodies.csv: column 'time [s]' has no data rows"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/plot_floating.py ${out}/no_bodies.csv -o ${out}/never)

# scripts/demo.sh, the whole job (label validation: minutes): it must print
# the paths of its plots and render, which must be images with data in them.
set(demo ${CMAKE_CURRENT_BINARY_DIR}/demo)
add_test(NAME scripts.demo
         COMMAND ${check} --timeout 1800 --png ${demo}/boulder_render.png --min-bytes 20000 --min-ink 0.3
                 --file ${demo}/gauge_x1.03.png --file ${demo}/boulder_motion.png
                 --stdout-has "gauge plot           ${demo}/gauge_x1.03.png"
                 --stdout-has "boulder plot         ${demo}/boulder_motion.png"
                 --stdout-has "boulder render       ${demo}/boulder_render.png"
                 -- ${PROJECT_SOURCE_DIR}/scripts/demo.sh ${demo})
set_tests_properties(scripts.demo PROPERTIES LABELS validation TIMEOUT 2000 RESOURCE_LOCK xvfb
  ENVIRONMENT "SURGE_BUILD_DIR=${CMAKE_BINARY_DIR}")

# --help exits 0 and names every option, with its argument as the help lists it.
function(add_help_test name command)
  set(wanted)
  foreach(option IN LISTS ARGN)
    list(APPEND wanted "--stdout-has=${option}")
  endforeach()
  add_test(NAME scripts.${name}.help COMMAND ${check} ${wanted} -- ${command} --help)
endfunction()
add_help_test(plot_gauge "${SURGE_SCRIPTS_PYTHON};${scripts}/plot_gauge.py"
  "--sim-col NAME" "--zero {first,mean-before-peak,none}" "--exp FILE.csv" "--exp-col NAME"
  "--exp-time-col NAME" "--exp-units TIME,LENGTH" "--theory H,h" "--align {peak,none}"
  "--title TITLE" "-o OUT, --output OUT")
add_help_test(plot_displacement "${SURGE_SCRIPTS_PYTHON};${scripts}/plot_displacement.py"
  "--scaled, --no-scaled" "--boulders B111,B112" "--exp FILE.csv" "--title TITLE"
  "-o OUT, --output OUT")
add_help_test(study_report "${SURGE_SCRIPTS_PYTHON};${scripts}/study_report.py"
  "--study STUDY.xml" "--convergence DIR2" "-o PAGE, --output PAGE")
add_help_test(render_particles "${scripts}/render_particles.sh"
  "--bodies FILE" "--time T" "--field NAME" "--size WxH" "--box XMIN,ZMIN,XMAX,ZMAX"
  "--around-mk MK" "--margin M" "-o OUT.png, --output OUT.png")
add_help_test(plot_floating "${SURGE_SCRIPTS_PYTHON};${scripts}/plot_floating.py"
  "--body MKBOUND|NAME" "--moving-speed V" "--title TITLE" "-o OUT, --output OUT")
set_tests_properties(scripts.render_particles.help PROPERTIES RESOURCE_LOCK xvfb)

# The output estimate the run printed before its first step (issue 15) against the part
# files it wrote: 6 parts of the 13,388-particle flat flume. The .h5 size is exact to its
# metadata; the .vtu per particle was measured on moving water (49.3 bytes, 50 used), and
# part_0000 (all at rest) compresses to half of it, so the estimate may exceed the files by
# up to ~1/6 x 1/2 of the vtu share (~5 %); 15 % allowed either way.
add_test(NAME scripts.small_run.output_estimate
         COMMAND ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_output_estimate.py ${run}/out 6 0.15)
set_tests_properties(scripts.small_run.output_estimate PROPERTIES FIXTURES_REQUIRED scripts_run)

# One header style across outputs, with 2-D quantities per metre of width (issue 15): the
# in-run gauges, floating.csv and excluded.csv of both runs (2-D cases), and what `surge post
# gauges|paddle|energy|floating` write from them; and the checker refuses a file with the
# old `time[s]` style and a 2-D mass in [kg] (data/bad_headers.csv).
set(headers ${CMAKE_CURRENT_BINARY_DIR}/headers)
add_test(NAME scripts.csv_headers
         COMMAND sh -c "mkdir -p '${headers}' && \
'$<TARGET_FILE:surge>' post gauges '${run}' --x 0.6 -o '${headers}/gauges.csv' && \
'$<TARGET_FILE:surge>' post paddle '${run}' --x 0.6 -o '${headers}/paddle.csv' && \
'$<TARGET_FILE:surge>' post energy '${bodyrun}' -o '${headers}/energy.csv' && \
'$<TARGET_FILE:surge>' post floating '${bodyrun}' -o '${headers}/floating_summary.csv' && \
${SURGE_SCRIPTS_PYTHON} '${CMAKE_CURRENT_SOURCE_DIR}/check_csv_headers.py' --per-metre '${headers}'/*.csv \
'${run}'/out/gauges/*.csv '${run}'/out/excluded.csv '${bodyrun}'/out/floating.csv '${bodyrun}'/out/excluded.csv")
set_tests_properties(scripts.csv_headers PROPERTIES FIXTURES_REQUIRED "scripts_run;scripts_body_run"
  PASS_REGULAR_EXPRESSION "check_csv_headers: [0-9]+ columns in 10 files, 0 bad")
add_test(NAME scripts.csv_headers.finds_bad
         COMMAND ${check} --rc 1 --stdout-has "1 files, 2 bad"
                 --stdout-has "bad_headers.csv: column 'time[s]': expected 'name' or 'name [unit]'"
                 --stdout-has "bad_headers.csv: column 'mass [kg]': a 2-D case gives it per metre of width ([kg/m])"
                 -- ${SURGE_SCRIPTS_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_csv_headers.py --per-metre
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/bad_headers.csv)

# stream_function_wave.py: at small height the wave of all orders is Stokes' second-order
# one, whose second harmonic is a_2 = k a^2 / 4 (3 - s^2) / s^3, s = tanh(kd): 4.8098e-05 m
# for H = 0.004 m, T = 0.64 s, d = 0.1 m (k = 11.851 1/m, by hand); higher orders change it
# by (ka)^2 ~ 6e-4. The check "a_2 = 4.80" asks the script for 4.8000-4.8099e-05, i.e.
# Stokes' value within 0.2 %. And the steep wave whose values
# tests/validation/test_wavemaker_validation.cpp holds (H = 0.04 m): a pin of the script's
# output, which Fenton's (1985) fifth-order Stokes theory confirms to 0.3 % (k 11.510 1/m,
# 2 a_1 / H 0.9265).
add_test(NAME scripts.stream_function_wave.stokes_limit
         COMMAND ${check} --stdout-has "a_2 = 4.80" --stdout-has "2 a_1 / H = 0.999"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/stream_function_wave.py 0.1 0.64 0.004)
add_test(NAME scripts.stream_function_wave.steep_reference
         COMMAND ${check} --stdout-has "k = 11.5050 rad/m (linear 11.8509" --stdout-has "2 a_1 / H = 0.9237"
                 -- ${SURGE_SCRIPTS_PYTHON} ${scripts}/stream_function_wave.py 0.1 0.64 0.04)

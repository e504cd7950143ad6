# seamline SAMPLE --detect --screenshot OUT: exit 0, a PNG of the window; a
# missing file: exit 1 and no PNG; --seam on the marked sample.
file(REMOVE ${OUT})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${SEAMLINE} ${SAMPLE} --detect --screenshot ${OUT}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "seamline --screenshot exited ${status}: ${out} ${err}")
endif()
if(NOT EXISTS ${OUT})
  message(FATAL_ERROR "seamline --screenshot wrote no ${OUT}")
endif()
file(READ ${OUT} header LIMIT 8 HEX)
if(NOT header STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "${OUT} is not a PNG (${header})")
endif()

set(missing_out ${OUT}.missing.png)
file(REMOVE ${missing_out})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${SEAMLINE} /nonexistent/cloud.pcd --screenshot ${missing_out}
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 1 OR EXISTS ${missing_out})
  message(FATAL_ERROR "a missing cloud must exit 1 without a screenshot; got ${status}: ${err}")
endif()
if(NOT err MATCHES "cloud.pcd")
  message(FATAL_ERROR "the message must name the file: ${err}")
endif()

# --seam on the marked sample with the green marker's ranges: a path, logged, and the screenshot.
set(seam_out ${OUT}.seam.png)
file(REMOVE ${seam_out})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${SEAMLINE} ${SEAM_SAMPLE} --config ${GREEN_CONFIG}
                        --seam --screenshot ${seam_out}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT EXISTS ${seam_out})
  message(FATAL_ERROR "seamline --seam --screenshot exited ${status}: ${out} ${err}")
endif()
# The default (red) ranges find no marker there: exit 1, the reason on stderr, no screenshot.
file(REMOVE ${seam_out})
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" ${SEAMLINE} ${SEAM_SAMPLE} --seam --screenshot ${seam_out}
                RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 1 OR EXISTS ${seam_out} OR NOT err MATCHES "colour")
  message(FATAL_ERROR "--seam without a marker of the range must exit 1 with the reason; got ${status}: ${err}")
endif()
execute_process(COMMAND ${SEAMLINE} --seam RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "--seam without a cloud must exit 2; got ${status}: ${err}")
endif()
execute_process(COMMAND ${SEAMLINE} --version RESULT_VARIABLE status OUTPUT_VARIABLE out)
if(NOT status EQUAL 0 OR NOT out MATCHES "^seamline [0-9]")
  message(FATAL_ERROR "--version: ${status} ${out}")
endif()
execute_process(COMMAND ${SEAMLINE} --bogus RESULT_VARIABLE status ERROR_VARIABLE err)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "an unknown option must exit 2; got ${status}")
endif()

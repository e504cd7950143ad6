# GUI tests: QtTest driving the real widgets, under Xvfb (VTK renders through
# Mesa there). One ctest test per test function; they share one lock, since
# several Xvfb servers started at once can race for a display. A high COST makes
# ctest start them first: they run one at a time, so the other core takes the
# other suites beside them instead of leaving a serial tail of GUI tests.
find_package(Qt5 REQUIRED COMPONENTS Widgets Test)
find_program(XVFB_RUN xvfb-run REQUIRED)
set(CMAKE_AUTOMOC ON)

add_library(seamline_gui_test_support STATIC gui_support.cpp image_compare.cpp)
target_include_directories(seamline_gui_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(seamline_gui_test_support PUBLIC seamline_app Qt5::Test PRIVATE seamline_warnings)
target_compile_definitions(seamline_gui_test_support PUBLIC
  SEAMLINE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SEAMLINE_BINARY_DIR="${PROJECT_BINARY_DIR}")

set(SEAMLINE_XVFB ${XVFB_RUN} -a -s "-screen 0 1600x1000x24")

function(seamline_gui_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;FUNCTIONS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE seamline_gui_test_support seamline_test_support seamline_sim seamline_warnings)
  foreach(fn ${ARG_FUNCTIONS})
    add_test(NAME gui.${name}.${fn} COMMAND ${SEAMLINE_XVFB} $<TARGET_FILE:${name}> ${fn})
    set_tests_properties(gui.${name}.${fn} PROPERTIES LABELS gui RESOURCE_LOCK xvfb COST 1000 TIMEOUT 300)
  endforeach()
endfunction()

seamline_gui_test(test_workbench SOURCES test_workbench.cpp FUNCTIONS
  openDetectAndCheckTheTableAgainstTheTruth
  tableShowsTheJointAndItsFitUp
  linesTableInFrontAtTheStart
  cancelMidwayKeepsTheOldState
  badFileShowsTheMessageAndKeepsTheSession
  exportWritesWhatTheReaderReadsBack
  sessionSavedAndOpenedInAFreshWindow
  unsavedChangesAreGuarded
  parameterChangeRerunsFromItsStageAndUndoes
  shortMemoryDropsTheRerunDataAndTheNextChangeRunsItAll
  impossibleParameterIsMarkedAndNotApplied
  selectionFollowsBetweenViewAndTable
  keepCheckBoxIsUndoable
  dropOpensAndRecentFilesReopen
  aCloudBeyondTheDrawBudgetIsDrawnAsAnEvenSubset)

seamline_gui_test(test_editing SOURCES test_editing.cpp FUNCTIONS
  translateByTypedValues
  translateByDragAndAlongTheLine
  dragAnEndAndTheRing
  lengthAndDelete
  trimTwoCrossingLines
  trimToFollowsTheOrderOfSelection
  splitMergeSnapAndTrimToPlaneByTheirButtons
  addByTwoPicksAndBoxSelect
  passThroughBoxKeepsWhatTheEngineKeeps
  editsSurviveAParameterChange)

seamline_gui_test(test_recovery SOURCES test_recovery.cpp FUNCTIONS
  killedWorkbenchIsOfferedAndRestored
  refusedOfferAndCleanExit)

seamline_gui_test(test_documents SOURCES test_documents.cpp FUNCTIONS
  theUnsavedQuestionComesOnceTheFileHasLoaded
  aMissingCloudOfASessionIsLocatedByHand
  aMillimetreCloudOpensInMetresOnlyWhenConfirmed
  aMillimetreCloudsSessionReopensInMetres
  unregisteredCloudsOpenedTogetherAreWarnedOf)

seamline_gui_test(test_input SOURCES test_input.cpp FUNCTIONS
  wheelOverThePanelsScrollsThemAndEditsNothing
  undoAndRedoKeysReachTheHistoryFromAField
  helpShowsTheGuideAndEveryKey
  workspaceIsRestoredAtTheNextStart
  aTypedParameterAppliesOnEnterThenReruns)

# The catalogue of bad inputs (docs/failure-catalogue.md), the workbench's paths.
seamline_gui_test(test_catalogue SOURCES test_catalogue.cpp FUNCTIONS
  badInputLeavesTheSessionAsItWas
  cancelOnABigCloudEndsTheJob
  everyCaseIsInTheCatalogue)

seamline_gui_test(test_rendering SOURCES test_rendering.cpp FUNCTIONS
  cornerSeamsFromTheSensor
  seamCheckFailsWithTheSeamsHidden
  cornerPlanesFromTheTop
  cornerPlanePatchesFromTheSide
  tjointHeightWithoutLines
  cloudDrawnInPiecesIsTheSinglePicture
  cloudDrawnAcrossRendersIsTheOnePicture
  allBlackRgbIsDrawnByHeight
  sparseScanGetsBiggerPoints)

seamline_gui_test(test_colour_tool SOURCES test_colour_tool.cpp FUNCTIONS
  greenRangesThroughTheSlidersExtractThePath
  pickColourCentresTheRanges
  pathToolsAreUndoableAndExportReadsBack
  hueRangeWrapsAroundRed)

seamline_gui_test(test_calibration_dialog SOURCES test_calibration_dialog.cpp FUNCTIONS
  importedPairsComputeAsTheEngineAndTheTruth
  aPairWithWeightZeroIsLeftOutAsByTheCli
  calibrationChangesAreUndoSteps
  sensorPointPickedInTheViewSnapsToTheCorner
  savedLoadedAppliedAndKeptBySession)

seamline_gui_test(test_hand_eye_dialog SOURCES test_hand_eye_dialog.cpp FUNCTIONS
  importedPairsComputeAsTheEngineAndTheTruth
  chessboardImagesFillThePairs
  appliedToTheSessionAsOneUndoStep
  badCellsAndFilesAreReportedInTheDialog)

seamline_gui_test(test_capture_robot_poses SOURCES test_capture_robot_poses.cpp FUNCTIONS
  twoSidesMergeIntoOneCloudWithBothFillets
  aLiveGrabJoinsTheRobotPoses)

# The command line's --screenshot, as a user runs it: exit 0 and a PNG.
add_test(NAME gui.seamline.screenshot
  COMMAND ${CMAKE_COMMAND} -DSEAMLINE=$<TARGET_FILE:seamline> -DXVFB_RUN=${XVFB_RUN}
          -DSAMPLE=${PROJECT_SOURCE_DIR}/data/samples/tjoint_kinect.pcd -DOUT=${CMAKE_CURRENT_BINARY_DIR}/screenshot.png
          -DSEAM_SAMPLE=${PROJECT_SOURCE_DIR}/data/samples/usweep_d435.pcd
          -DGREEN_CONFIG=${PROJECT_SOURCE_DIR}/config/green-marker.yaml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/screenshot_smoke.cmake)
set_tests_properties(gui.seamline.screenshot PROPERTIES LABELS gui RESOURCE_LOCK xvfb COST 1000 TIMEOUT 300)

# docs/man/seamline.1's synopsis against the program's own --help.
add_test(NAME gui.seamline.man_synopsis
         COMMAND ${CMAKE_COMMAND} -DSEAMLINE=$<TARGET_FILE:seamline> -DMAN=${PROJECT_SOURCE_DIR}/docs/man/seamline.1
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/man_synopsis.cmake)
set_tests_properties(gui.seamline.man_synopsis PROPERTIES LABELS gui TIMEOUT 120)

# The user guide's editing screenshots (written with SEAMLINE_DOCS_IMAGES=1).
seamline_gui_test(test_docs_images SOURCES test_docs_images.cpp FUNCTIONS editingScreenshots colourToolScreenshots
  calibrationScreenshot handEyeScreenshot captureScreenshot torchScreenshot curveScreenshot posesScreenshots)

# File > Capture: the simulator against its truth, OpenNI2's Dummy device, failing
# sources, record and play back.
seamline_gui_test(test_capture_dialog SOURCES test_capture_dialog.cpp FUNCTIONS
  simulatorPreviewAndGrabMatchTheTruth
  grabIsAnUndoStep
  aSlowDeviceOpensWithoutFreezingTheWindow
  openni2DummyDevicePreviews
  failingSourceIsReportedOnceAndTheDialogRecovers
  recordAndPlayBack
  previewDropsFramesItCannotShow
  unpluggedDeviceIsReportedOnceByTheFeed
  clippingDistanceDropsTheBackground
  recordFolderFollowsTheGrabFolder aRecordingPlaysAtItsRecordedRate)
target_link_libraries(test_capture_dialog PRIVATE seamline_capture)

# Torch poses and robot programs (issue 24): the headless --export-program, the
# export dialog against seamline-cli poses, the Poses panel's undo, the session.
seamline_gui_test(test_robot_program SOURCES test_robot_program.cpp FUNCTIONS
  headlessExportForEachFormat
  headlessExportErrorsKeepTheOldFile
  guiExportEqualsTheCli
  posesPanelEditsUndoAndRedo
  weldSettingsKeptInTheSession)
add_dependencies(test_robot_program seamline seamline-cli)

# The torch along the seams (issue 24, items 2 and 7): clearance, suggestion, slider.
seamline_gui_test(test_torch SOURCES test_torch.cpp FUNCTIONS
  wallBesideTheFilletIsFlaggedAndTheSuggestionClearsIt
  sliderPutsTheTorchAtEachPose
  detectionIsNotRefusedByACheck
  reportHasEveryKeptSeam)

# Path seams (issue 24, items 5 and 6): curves of a pipe on a plate, several colour paths.
seamline_gui_test(test_paths SOURCES test_paths.cpp FUNCTIONS
  curvesAreListedAndExportedAsTheCliDoes
  curvesAreEditedAsPathsWithUndo
  pathsTakeTheirOwnWeldSettings
  curvesAreCheckedForTorchClearance
  twoColourPathsFromOneCloud)
add_dependencies(test_paths seamline-cli)

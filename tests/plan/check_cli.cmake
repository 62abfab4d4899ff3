# Runs a CLI (zermelo-plan, zermelo, zermelo-server) once and checks its exit code and output
# (cmake -P script for ctest).
#   BIN            the binary
#   ARGS           its arguments, separated by '|'
#   EXPECT_RC      the exit code wanted
#   STDOUT_REGEX   optional: stdout must match
#   STDERR_REGEX   optional: stderr must match, and then be exactly one line with stdout empty
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND "${BIN}" ${args}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(report "${BIN} ${args}\n  exit code: ${rc}\n  stdout: ${out}\n  stderr: ${err}")
if(NOT rc STREQUAL "${EXPECT_RC}")
  message(FATAL_ERROR "expected exit code ${EXPECT_RC}\n${report}")
endif()
if(DEFINED STDOUT_REGEX AND NOT out MATCHES "${STDOUT_REGEX}")
  message(FATAL_ERROR "stdout does not match '${STDOUT_REGEX}'\n${report}")
endif()
if(DEFINED STDERR_REGEX)
  if(NOT err MATCHES "${STDERR_REGEX}")
    message(FATAL_ERROR "stderr does not match '${STDERR_REGEX}'\n${report}")
  endif()
  if(NOT err MATCHES "^[^\n]+\n$")
    message(FATAL_ERROR "stderr is not exactly one line\n${report}")
  endif()
  if(NOT out STREQUAL "")
    message(FATAL_ERROR "stdout is not empty\n${report}")
  endif()
endif()

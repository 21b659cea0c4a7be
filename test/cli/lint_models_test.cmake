# Runs scripts/lint-models (the CI step of docs/ci.md) as a pipeline would and checks what it
# leaves behind: the exit status and one SARIF 2.1.0 document with the findings.
# cmake -DSINEW=<binary> -DROOT=<project root> -DWORK=<scratch dir> -P lint_models_test.cmake
file(MAKE_DIRECTORY "${WORK}")

function(lint_models expected_rc sarif)
  execute_process(COMMAND bash "${ROOT}/scripts/lint-models" -b "${SINEW}" -o "${sarif}" ${ARGN}
                  WORKING_DIRECTORY "${ROOT}" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "lint-models ${ARGN}: exit ${rc}, expected ${expected_rc}\n${out}\n${err}")
  endif()
  file(READ "${sarif}" doc)
  string(JSON version ERROR_VARIABLE bad GET "${doc}" version)
  if(bad OR NOT version STREQUAL "2.1.0")
    message(FATAL_ERROR "${sarif} is not a SARIF 2.1.0 document: ${bad}\n${doc}")
  endif()
  string(JSON runs LENGTH "${doc}" runs)
  if(NOT runs EQUAL 1)
    message(FATAL_ERROR "${sarif}: ${runs} runs, expected one document for the whole lint")
  endif()
  string(JSON tool GET "${doc}" runs 0 tool driver name)
  if(NOT tool STREQUAL "sinew")
    message(FATAL_ERROR "${sarif}: tool ${tool}")
  endif()
  set(doc "${doc}" PARENT_SCOPE)
endfunction()

# Every example model: no errors (warnings allowed), so the step passes.
lint_models(0 "${WORK}/examples.sarif" examples)

# A broken model fails the step (exit 1) and its error is in the SARIF with its location.
lint_models(1 "${WORK}/broken.sarif" test/golden/frontend/fail_unit_mismatch.sinew examples/legacy)
string(JSON rule GET "${doc}" runs 0 results 0 ruleId)
string(JSON uri GET "${doc}" runs 0 results 0 locations 0 physicalLocation artifactLocation uri)
if(NOT rule STREQUAL "E0301" OR NOT uri MATCHES "fail_unit_mismatch.sinew$")
  message(FATAL_ERROR "broken.sarif: first result ${rule} at ${uri}, expected E0301 there")
endif()

# Excluding it (-x GLOB) passes again; -Werror after -- reaches sinew check.
lint_models(0 "${WORK}/excluded.sarif" -x "test/golden/*" test/golden/frontend/fail_unit_mismatch.sinew examples/legacy)
lint_models(1 "${WORK}/werror.sarif" test/golden/lint/warn_orphan_node.sinew -- -Werror)

# Process tests of armrehab-cli export (research formats). The FHIR bundles
# are validated with the official R4 JSON schema by node when
# scripts/test.d/pre-fhir.sh has installed the validator
# (ARMREHAB_FHIR_VALIDATOR_MODULES; ARMREHAB_TEST_FHIR_REQUIRED=1 fails instead of skipping).
target_sources(cli_tests PRIVATE export_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE armrehab_db)

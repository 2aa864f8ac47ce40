// test_main.cpp: Catch2 entry point for the grainfrac test suite.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

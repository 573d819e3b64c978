// Boost.Test entry point of test_analytic (the other test_*.cpp files only add cases).
#define BOOST_TEST_MODULE particula_analytic
#include <boost/test/unit_test.hpp>

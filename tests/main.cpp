#define BOOST_TEST_MODULE sciagraph
#include <boost/test/unit_test.hpp>

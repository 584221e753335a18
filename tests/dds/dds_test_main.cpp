// main() of the DDS tests: the project's loopback configuration, then every test.
#include <gtest/gtest.h>

#include "dds/project_config.h"

int main(int argc, char** argv) {
  swima::dds::UseProjectConfigUnlessSet();
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

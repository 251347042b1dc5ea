//! \file save_victim.cpp
//! The process the atomic-save test kills (kill_test.cpp): saves victim project B, then A,
//! then B again, and so on, to one path with tuft::saveProject, until it is killed. It writes
//! "ready\n" to stdout once both projects are built, so that the killer's random delay
//! starts where the saving does.
//!   save_victim <path>

#include "victim_projects.h"

#include "tuft/error.h"
#include "tuft/project.h"

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: save_victim <path>\n";
    return 2;
  }
  const tuft::Project projects[2] = {tuft::reliability::victimProject(0),
                                     tuft::reliability::victimProject(1)};
  std::cout << "ready" << std::endl;
  try {
    for (unsigned long i = 1;; ++i) tuft::saveProject(projects[i % 2], argv[1]);
  } catch (const tuft::Error& e) {
    std::cerr << "save_victim: " << e.what() << "\n";
    return 1;
  }
}

#pragma once
// `capsph study STUDY_FILE`: the dynamic-contact-angle study of the capillary tube
// (docs/method.md section 6, docs/study.md). Every run is a child `capsph run` of the study's scene
// with --set overrides, up to `jobs` at once; runs whose directory already holds the same
// completed run are reused. Each run is measured from its series.csv and the power law
// |cos theta_s - cos theta_d| = A Ca^B is fitted per direction, with and without the interfacial
// viscous force.
#include <iosfwd>
#include <string>

namespace capsph {

struct StudyArguments {
  std::string study_file;
  std::string out;      // default output/study/<study name>
  int jobs = 0;         // 0: the study file's jobs, else the number of cores / threads per run
  int threads = 0;      // 0: the study file's threads (default 1)
  std::string backend;  // passed to every run; empty: the runs' default
  bool force = false;   // rerun even the runs whose directories match
  bool no_figures = false;
  bool check = false;  // read and plan everything, print the plan, run and write nothing
};

// Returns the exit code: 0 every run completed (a fit may still lack points), 1 a run failed
// (listed with its log), 128 + signal when stopped by SIGINT/SIGTERM. A bad study file, scene or
// override throws SceneError before anything is written (the program's exit code 2).
int study_command(const StudyArguments& args, const std::string& command_line, std::ostream& out);

}  // namespace capsph

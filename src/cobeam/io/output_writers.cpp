#include "cobeam/io/output_writer.hpp"

namespace cobeam {

// One line per writer, each defined in its own file, in the order they write at a state. The
// slices come before the frames, as they were written before: the two share the state's stresses.
OutputWriterEntry series_output();
OutputWriterEntry slice_output();
OutputWriterEntry frame_output();
OutputWriterEntry lammps_dump_output();

const std::vector<OutputWriterEntry>& output_writers() {
  static const std::vector<OutputWriterEntry> table = {series_output(), slice_output(), frame_output(),
                                                               lammps_dump_output()};
  return table;
}

}  // namespace cobeam

// The HDF5 loader of a runtime built without HDF5 (propload_rt_nohdf5).
#include "table_file.hpp"

namespace propload::rt {

std::string load_hdf5_table(const std::string&, TableSet&, bool) {
    return "this runtime is built without HDF5: convert the table with "
           "`propload export --format rt-binary IN.h5 OUT.bin`, or link propload_rt";
}

} // namespace propload::rt

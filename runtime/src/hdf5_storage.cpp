#include "hdf5_storage.hpp"

namespace propload::rt {

namespace {

// Whether unchunked storage holds exactly the dataset's points.
bool storage_holds_shape(hid_t dataset) {
    const hid_t space = H5Dget_space(dataset), type = H5Dget_type(dataset);
    const hssize_t points = space >= 0 ? H5Sget_simple_extent_npoints(space) : -1;
    const std::size_t element = type >= 0 ? H5Tget_size(type) : 0;
    if (space >= 0) H5Sclose(space);
    if (type >= 0) H5Tclose(type);
    return points >= 0 && element > 0 &&
           H5Dget_storage_size(dataset) == static_cast<hsize_t>(points) * element;
}

} // namespace

std::string storage_problem(hid_t dataset) {
    const hid_t dcpl = H5Dget_create_plist(dataset);
    if (dcpl < 0) return "cannot read its storage properties";
    const int external = H5Pget_external_count(dcpl);
    const H5D_layout_t layout = H5Pget_layout(dcpl);
    H5Pclose(dcpl);
    if (external != 0) return "data held in an external file are refused";
    if (layout != H5D_CONTIGUOUS && layout != H5D_CHUNKED && layout != H5D_COMPACT)
        return "virtual or unknown storage layout";
    if (layout != H5D_CHUNKED && !storage_holds_shape(dataset))
        return "its storage does not hold its shape";
    return "";
}

} // namespace propload::rt

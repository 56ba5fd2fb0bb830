// Reader of DICOM image series through GDCM. Given a directory, it loads the one image series
// in it (several series: InputError listing them); given a file, the series of the files beside
// it that share its SeriesInstanceUID, or the file alone when it is multi-frame (RT Dose with
// GridFrameOffsetVector). Slices are sorted along the slice normal and must be evenly spaced
// (dicom_geometry.hpp); pixel data in any transfer syntax GDCM decodes (JPEG, JPEG-LS,
// JPEG 2000, RLE, deflate, big endian); values = stored * RescaleSlope + RescaleIntercept
// (times DoseGridScaling for RT Dose). world_from_index maps to patient RAS (DESIGN.md §1).
//
// read_dicom_series() is declared in readers.hpp; it throws InputError naming the file, the DICOM
// tag and what was expected.
#pragma once

#include "readers.hpp"

#include "vtk_writer.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersion.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include "io/atomic_file.h"
#include "orient_derived.h"

namespace fsph::tools {
namespace {

int vtk_type(FieldType t) {
  switch (t) {
    case FieldType::f32: return VTK_FLOAT;
    case FieldType::f64: return VTK_DOUBLE;
    case FieldType::u8: return VTK_UNSIGNED_CHAR;
    case FieldType::u16: return VTK_UNSIGNED_SHORT;
    case FieldType::u32: return VTK_UNSIGNED_INT;
  }
  return VTK_DOUBLE;
}

vtkSmartPointer<vtkDataArray> new_array(const std::string& name, FieldType t, int ncomp, vtkIdType n) {
  auto a = vtkSmartPointer<vtkDataArray>::Take(vtkDataArray::CreateDataArray(vtk_type(t)));
  a->SetName(name.c_str());
  a->SetNumberOfComponents(ncomp);
  a->SetNumberOfTuples(n);
  return a;
}

// Same layout (particle-major, same type) as VTK's array-of-structs storage: one copy.
vtkSmartPointer<vtkDataArray> field_array(const std::string& name, const SnapshotField& f, vtkIdType n) {
  if (f.data.size() != std::size_t(n) * std::size_t(f.ncomp) * field_type_size(f.type))
    throw std::runtime_error("field '" + f.name + "' does not hold np values");
  auto a = new_array(name, f.type, f.ncomp, n);
  if (!f.data.empty()) std::memcpy(a->GetVoidPointer(0), f.data.data(), f.data.size());
  return a;
}

// orient holds a11 a22 a33 a12 a13 a23; the 3x3 row-major symmetric tensor is what
// ParaView's Tensor Glyph reads.
vtkSmartPointer<vtkDataArray> tensor_array(const SnapshotField& f, vtkIdType n) {
  static const int from[9] = {0, 3, 4, 3, 1, 5, 4, 5, 2};
  auto a = new_array("orient", f.type, 9, n);
  for (vtkIdType i = 0; i < n; ++i)
    for (int c = 0; c < 9; ++c) a->SetComponent(i, c, f.get(std::size_t(i), from[c]));
  return a;
}

// Eigenvalues (largest first), principal direction and alignment of a (orient_derived.h).
void add_orient_derived(vtkPointData* pd, const Snapshot& s, const SnapshotField& f, vtkIdType n) {
  auto w = new_array("orient_eigenvalues", f.type, 3, n);
  auto p = new_array("orient_principal", f.type, 3, n);
  auto al = new_array("orient_alignment", f.type, 1, n);
  const SnapshotField* has = s.find("has_orient");
  for (vtkIdType i = 0; i < n; ++i) {
    const OrientDerived d = orient_derived(f, has, std::size_t(i));
    for (int c = 0; c < 3; ++c) {
      w->SetComponent(i, c, d.w[c]);
      p->SetComponent(i, c, d.p[c]);
    }
    al->SetComponent(i, 0, d.alignment);
  }
  pd->AddArray(w);
  pd->AddArray(p);
  pd->AddArray(al);
}

}  // namespace

bool vtk_available() { return true; }
std::string vtk_version() { return vtkVersion::GetVTKVersion(); }

void write_vtp(const std::string& path, const Snapshot& s) {
  const SnapshotField* pos = s.find("pos");
  if (!pos || pos->ncomp > 3) throw std::runtime_error("'" + path + "': snapshot has no 'pos' field of 1-3 components");
  const auto n = static_cast<vtkIdType>(s.np);

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) {
    double x[3] = {0, 0, 0};
    for (int c = 0; c < pos->ncomp; ++c) x[c] = pos->get(std::size_t(i), c);
    points->SetPoint(i, x);
  }
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfValues(n + 1);
  conn->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) conn->SetValue(i, i);
  vtkNew<vtkCellArray> verts;
  verts->SetData(offsets, conn);

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetVerts(verts);
  vtkPointData* pd = poly->GetPointData();
  for (const auto& f : s.fields) {
    if (f.name == "orient" && f.ncomp == 6) {
      pd->AddArray(tensor_array(f, n));
      pd->AddArray(field_array("orient6", f, n));
      add_orient_derived(pd, s, f, n);
    } else {
      pd->AddArray(field_array(f.name, f, n));
    }
  }
  if (const SnapshotField* kind = s.find("kind"); kind && !s.find("fluid")) {
    vtkNew<vtkUnsignedCharArray> fluid;
    fluid->SetName("fluid");
    fluid->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) fluid->SetValue(i, kind->get(std::size_t(i)) == 2 ? 1 : 0);
    pd->AddArray(fluid);
  }
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(s.time);
  poly->GetFieldData()->AddArray(time);

  const std::string tmp = atomic_temp_path(path);
  vtkObject::GlobalWarningDisplayOff();  // our message below names the file instead
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetFileName(tmp.c_str());
  w->SetInputData(poly);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetHeaderTypeToUInt64();  // arrays over 4 GiB
  if (w->Write() != 1 || w->GetErrorCode() != vtkErrorCode::NoError) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " +
                             vtkErrorCode::GetStringFromErrorCode(w->GetErrorCode()));
  }
  commit_file_atomic(tmp, path);
}

void check_vtp(const std::string& path, std::string* report) {
  vtkObject::GlobalWarningDisplayOff();
  vtkNew<vtkXMLPolyDataReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error("'" + path + "' is not a readable .vtp file");
  r->SetFileName(path.c_str());
  r->Update();
  if (r->GetErrorCode() != vtkErrorCode::NoError || !r->GetOutput())
    throw std::runtime_error("cannot read '" + path + "': " + vtkErrorCode::GetStringFromErrorCode(r->GetErrorCode()));
  vtkPolyData* p = r->GetOutput();
  *report = "points " + std::to_string(p->GetNumberOfPoints()) + "\nverts " +
            std::to_string(p->GetNumberOfVerts()) + "\n";
  vtkPointData* pd = p->GetPointData();
  for (int k = 0; k < pd->GetNumberOfArrays(); ++k) {
    vtkDataArray* a = pd->GetArray(k);
    if (!a) continue;
    *report += std::string("array ") + (a->GetName() ? a->GetName() : "?") + " " +
               std::to_string(a->GetNumberOfComponents()) + " " + a->GetDataTypeAsString() + "\n";
  }
}

}  // namespace fsph::tools

// An outside program using ftk: loads a DH CSV (pa10.csv) and prints the tool pose and the
// singular values of the pose Jacobian. Built by tests/cmake/*/ the three ways users consume ftk.
#include <ftk/ftk.hpp>
#include <iostream>
#ifdef FTK_CONSUMER_URDF  // the optional component's headers compile in the consumer's standard
#include <ftk/urdf/urdf.hpp>
#endif

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: consumer FILE.csv\n";
    return 2;
  }
  const ftk::DhTable table = ftk::io::read_dh_csv(argv[1]);
  const ftk::ModelX model(table);
  ftk::DataX data(model);
  ftk::compute_kinematics(model, data, table.configuration());
  ftk::JacobianSvd<ftk::Task::pose> svd(model.dof());
  svd.compute(data);
  const Eigen::Quaterniond q(data.tool.linear());
  const Eigen::IOFormat row(Eigen::FullPrecision, Eigen::DontAlignCols, " ", " ");
  std::cout << "dof " << model.dof() << "\nposition "
            << data.tool.translation().transpose().format(row) << "\nquaternion (x y z w) "
            << q.coeffs().transpose().format(row) << "\nsigma "
            << svd.sigma().transpose().format(row) << "\n";
  return 0;
}

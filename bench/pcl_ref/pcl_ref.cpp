// Reference computations with PCL 1.13 for sortbot's parity test and benchmark.
//
//   pcl_ref normals CLOUD.pcd RADIUS OUT.f32                 N x 3 normals (towards origin)
//   pcl_ref iss CLOUD.pcd RESOLUTION OUT.txt                 ISS keypoint indices, one a line
//   pcl_ref cshot CLOUD.pcd NORMALS.f32 KEYPOINTS.txt RADIUS OUT.f32
//                                                            K x (1344 + 9) CSHOT + frame
//   pcl_ref pipeline FRAME.pcd REPEATS                       stage timings (ms), as JSON
//
// CLOUD.pcd: x y z rgba. NORMALS.f32 / OUT.f32: raw little-endian float32, row-major.
// Build: g++ -O2 -fopenmp -std=c++17 pcl_ref.cpp $(pkg-config --cflags --libs pcl_common
//        pcl_io pcl_features pcl_search pcl_kdtree pcl_keypoints pcl_filters
//        pcl_segmentation pcl_sample_consensus)
#include <pcl/features/normal_3d_omp.h>
#include <pcl/features/shot_omp.h>
#include <pcl/filters/extract_indices.h>
#include <pcl/filters/passthrough.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/pcd_io.h>
#include <pcl/keypoints/iss_3d.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using Point = pcl::PointXYZRGBA;
using Cloud = pcl::PointCloud<Point>;
using Normals = pcl::PointCloud<pcl::Normal>;

static Cloud::Ptr load(const std::string &path) {
  Cloud::Ptr cloud(new Cloud);
  if (pcl::io::loadPCDFile<Point>(path, *cloud) < 0) {
    std::cerr << "cannot read " << path << "\n";
    std::exit(2);
  }
  return cloud;
}

static void write_f32(const std::string &path, const std::vector<float> &v) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char *>(v.data()), v.size() * sizeof(float));
}

static Normals::Ptr normals_of(const Cloud::Ptr &cloud, double radius, int threads) {
  pcl::NormalEstimationOMP<Point, pcl::Normal> ne(threads);
  pcl::search::KdTree<Point>::Ptr tree(new pcl::search::KdTree<Point>);
  ne.setSearchMethod(tree);
  ne.setInputCloud(cloud);
  ne.setRadiusSearch(radius);
  ne.setViewPoint(0, 0, 0);
  Normals::Ptr out(new Normals);
  ne.compute(*out);
  return out;
}

static pcl::PointIndices::Ptr iss_of(const Cloud::Ptr &cloud, double res, int threads) {
  pcl::ISSKeypoint3D<Point, Point> iss;
  pcl::search::KdTree<Point>::Ptr tree(new pcl::search::KdTree<Point>);
  iss.setSearchMethod(tree);
  iss.setSalientRadius(6 * res);
  iss.setNonMaxRadius(4 * res);
  iss.setThreshold21(0.975);
  iss.setThreshold32(0.975);
  iss.setMinNeighbors(5);
  iss.setNumberOfThreads(threads);
  iss.setInputCloud(cloud);
  Cloud kp;
  iss.compute(kp);
  pcl::PointIndices::Ptr idx(new pcl::PointIndices(*iss.getKeypointsIndices()));
  return idx;
}

static pcl::PointCloud<pcl::SHOT1344>::Ptr cshot_of(const Cloud::Ptr &cloud,
                                                  const Normals::Ptr &normals,
                                                  const std::vector<int> &kp, double radius,
                                                  int threads) {
  Cloud::Ptr keypoints(new Cloud);
  for (int i : kp) keypoints->push_back((*cloud)[i]);
  pcl::SHOTColorEstimationOMP<Point, pcl::Normal, pcl::SHOT1344> est(true, true, threads);
  pcl::search::KdTree<Point>::Ptr tree(new pcl::search::KdTree<Point>);
  est.setSearchMethod(tree);
  est.setRadiusSearch(radius);
  est.setInputCloud(keypoints);
  est.setSearchSurface(cloud);
  est.setInputNormals(normals);
  pcl::PointCloud<pcl::SHOT1344>::Ptr out(new pcl::PointCloud<pcl::SHOT1344>);
  est.compute(*out);
  return out;
}

static double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// The same stages as sortbot.perception.pipeline, built on PCL, timed stage by stage.
static int pipeline(const std::string &path, int repeats) {
  Cloud::Ptr frame = load(path);
  std::vector<double> t(8, 0.0);
  size_t n_clusters = 0, n_kp = 0;
  for (int r = 0; r < repeats; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    Cloud::Ptr valid(new Cloud);
    pcl::PassThrough<Point> pass;
    pass.setInputCloud(frame);
    pass.setFilterFieldName("z");
    pass.setFilterLimits(0.3, 3.0);
    pass.filter(*valid);
    t[0] += ms_since(t0);

    t0 = std::chrono::steady_clock::now();
    Cloud::Ptr coarse(new Cloud);
    pcl::VoxelGrid<Point> vg;
    vg.setInputCloud(valid);
    vg.setLeafSize(0.006f, 0.006f, 0.006f);
    vg.filter(*coarse);
    pcl::SACSegmentation<Point> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(0.01);
    seg.setMaxIterations(200);
    seg.setInputCloud(coarse);
    pcl::PointIndices::Ptr inliers(new pcl::PointIndices);
    pcl::ModelCoefficients::Ptr coeff(new pcl::ModelCoefficients);
    seg.segment(*inliers, *coeff);
    t[1] += ms_since(t0);
    if (inliers->indices.size() < 3) return 1;

    t0 = std::chrono::steady_clock::now();
    Cloud::Ptr table(new Cloud), hull(new Cloud), objects(new Cloud);
    pcl::ExtractIndices<Point> ex;
    ex.setInputCloud(coarse);
    ex.setIndices(inliers);
    ex.filter(*table);
    pcl::ConvexHull<Point> ch;
    ch.setInputCloud(table);
    ch.setDimension(2);
    ch.reconstruct(*hull);
    pcl::ExtractPolygonalPrismData<Point> prism;
    prism.setInputCloud(valid);
    prism.setInputPlanarHull(hull);
    prism.setHeightLimits(0.008, 0.5);
    pcl::PointIndices::Ptr above(new pcl::PointIndices);
    prism.segment(*above);
    ex.setInputCloud(valid);
    ex.setIndices(above);
    ex.filter(*objects);
    Cloud::Ptr obj(new Cloud);
    vg.setInputCloud(objects);
    vg.setLeafSize(0.003f, 0.003f, 0.003f);
    vg.filter(*obj);
    t[2] += ms_since(t0);

    t0 = std::chrono::steady_clock::now();
    pcl::search::KdTree<Point>::Ptr tree(new pcl::search::KdTree<Point>);
    tree->setInputCloud(obj);
    std::vector<pcl::PointIndices> clusters;
    pcl::EuclideanClusterExtraction<Point> ec;
    ec.setClusterTolerance(0.01);
    ec.setMinClusterSize(60);
    ec.setMaxClusterSize(200000);
    ec.setSearchMethod(tree);
    ec.setInputCloud(obj);
    ec.extract(clusters);
    n_clusters = clusters.size();
    t[3] += ms_since(t0);

    t0 = std::chrono::steady_clock::now();
    Normals::Ptr normals = normals_of(obj, 0.01, 2);
    t[4] += ms_since(t0);

    t0 = std::chrono::steady_clock::now();
    pcl::PointIndices::Ptr kp = iss_of(obj, 0.003, 2);
    std::vector<int> kpv(kp->indices.begin(), kp->indices.end());
    // plus a uniform subsample, as sortbot does (descriptors on denser keypoints)
    Cloud::Ptr uni(new Cloud);
    pcl::VoxelGrid<Point> ug;
    ug.setInputCloud(obj);
    ug.setLeafSize(0.01f, 0.01f, 0.01f);
    ug.filter(*uni);
    for (const auto &p : uni->points) {
      std::vector<int> nn(1);
      std::vector<float> d(1);
      if (tree->nearestKSearch(p, 1, nn, d) > 0) kpv.push_back(nn[0]);
    }
    n_kp = kpv.size();
    t[5] += ms_since(t0);

    t0 = std::chrono::steady_clock::now();
    auto desc = cshot_of(obj, normals, kpv, 0.03, 2);
    t[6] += ms_since(t0);
  }
  const char *names[] = {"pass_through", "plane", "above_table", "cluster", "normals", "keypoints",
                         "cshot"};
  std::printf("{");
  double total = 0;
  for (int i = 0; i < 7; ++i) {
    std::printf("\"%s\": %.3f, ", names[i], t[i] / repeats);
    total += t[i] / repeats;
  }
  std::printf("\"total\": %.3f, \"clusters\": %zu, \"keypoints\": %zu}\n", total, n_clusters, n_kp);
  return 0;
}

int main(int argc, char **argv) {
  pcl::console::setVerbosityLevel(pcl::console::L_ERROR);
  if (argc < 2) {
    std::cerr << "usage: pcl_ref normals|iss|cshot|pipeline ...\n";
    return 2;
  }
  std::string mode = argv[1];
  if (mode == "normals" && argc == 5) {
    Cloud::Ptr cloud = load(argv[2]);
    Normals::Ptr n = normals_of(cloud, std::stod(argv[3]), 1);
    std::vector<float> out;
    for (const auto &p : n->points) {
      out.push_back(p.normal_x);
      out.push_back(p.normal_y);
      out.push_back(p.normal_z);
    }
    write_f32(argv[4], out);
    return 0;
  }
  if (mode == "iss" && argc == 5) {
    Cloud::Ptr cloud = load(argv[2]);
    pcl::PointIndices::Ptr idx = iss_of(cloud, std::stod(argv[3]), 1);
    std::ofstream out(argv[4]);
    for (int i : idx->indices) out << i << "\n";
    return 0;
  }
  if (mode == "cshot" && argc == 7) {
    Cloud::Ptr cloud = load(argv[2]);
    Normals::Ptr normals(new Normals);
    std::ifstream nin(argv[3], std::ios::binary);
    for (size_t i = 0; i < cloud->size(); ++i) {
      float v[3];
      nin.read(reinterpret_cast<char *>(v), sizeof v);
      pcl::Normal nrm;
      nrm.normal_x = v[0];
      nrm.normal_y = v[1];
      nrm.normal_z = v[2];
      normals->push_back(nrm);
    }
    std::vector<int> kp;
    std::ifstream kin(argv[4]);
    for (int i; kin >> i;) kp.push_back(i);
    auto desc = cshot_of(cloud, normals, kp, std::stod(argv[5]), 1);
    std::vector<float> out;
    for (const auto &d : desc->points) {
      out.insert(out.end(), d.descriptor, d.descriptor + 1344);
      out.insert(out.end(), d.rf, d.rf + 9);
    }
    write_f32(argv[6], out);
    return 0;
  }
  if (mode == "pipeline" && argc == 4) return pipeline(argv[2], std::stoi(argv[3]));
  std::cerr << "bad arguments for " << mode << "\n";
  return 2;
}

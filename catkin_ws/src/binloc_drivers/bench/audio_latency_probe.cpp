// audio_latency_probe: the measuring end of bench/audio_capture_bench. A separate ROS node that
// subscribes to the capture nodelet's audio over TCPROS for `duration` seconds and reports
//  - capture -> remote subscriber latency of every chunk (arrival minus the capture time of the
//    chunk's last frame; header.stamp is the first frame's, so add (frames - 1) / rate),
//  - the nodelet's own capture -> publish latency (p50/p99 over its last 1000 chunks, from
//    /diagnostics),
//  - lost chunks (index gaps) and xruns,
//  - CPU time of the nodelet manager and of the fake card's producer over the window, from
//    /proc/<pid>/stat (the manager's pid from the ROS master, the producer's from the card's
//    header), as a percentage of one core.
// Private parameters: duration (30 s), manager (node name, "/manager"), shm (the fake card).
#include <binloc_msgs/BinauralAudio.h>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <ros/ros.h>
#include <unistd.h>
#include <xmlrpcpp/XmlRpcClient.h>

#include "binloc/rt/percentiles.h"
#include "binloc_drivers/audio/fake_audio_ring.h"

#include <algorithm>
#include <fstream>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

namespace {

using binloc::rt::percentile;

std::mutex g_mutex;
std::vector<double> g_latency_ms;
uint64_t g_chunks = 0, g_gaps = 0, g_next = 0;
uint32_t g_xruns_first = 0, g_xruns_last = 0;
std::string g_p50 = "?", g_p99 = "?", g_info;

void onAudio(const binloc_msgs::BinauralAudioConstPtr& msg) {
  const ros::Time now = ros::Time::now();
  const size_t frames = msg->samples.size() / std::max<uint32_t>(msg->channel_count, 1);
  const ros::Time last = msg->header.stamp + ros::Duration((frames - 1) / msg->sample_rate);
  std::lock_guard<std::mutex> lock(g_mutex);
  g_latency_ms.push_back((now - last).toSec() * 1e3);
  if (g_chunks == 0) {
    g_xruns_first = msg->xrun_count;
    std::ostringstream s;
    s << msg->sample_rate << " Hz, " << msg->channel_count << " channels, chunk " << frames << " frames";
    g_info = s.str();
  } else if (msg->first_sample_index != g_next) {
    ++g_gaps;
  }
  g_next = msg->first_sample_index + frames;
  g_xruns_last = msg->xrun_count;
  ++g_chunks;
}

void onDiagnostics(const diagnostic_msgs::DiagnosticArrayConstPtr& a) {
  for (const auto& s : a->status) {
    if (s.name.find(": audio capture") == std::string::npos) continue;
    std::lock_guard<std::mutex> lock(g_mutex);
    for (const auto& kv : s.values) {
      if (kv.key == "capture-to-publish latency p50 (ms)") g_p50 = kv.value;
      if (kv.key == "capture-to-publish latency p99 (ms)") g_p99 = kv.value;
    }
  }
}

// The pid of a ROS node, asked of the node itself (its XML-RPC getPid) via the master.
int pidOf(const std::string& node) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = node;
  if (!ros::master::execute("lookupNode", args, result, payload, false) || static_cast<int>(result[0]) != 1) return -1;
  std::string uri = result[2];
  const size_t host_begin = uri.find("//") + 2, port_begin = uri.rfind(':');
  XmlRpc::XmlRpcClient client(uri.substr(host_begin, port_begin - host_begin).c_str(),
                              std::stoi(uri.substr(port_begin + 1)), "/");
  XmlRpc::XmlRpcValue pid_args, pid;
  pid_args[0] = ros::this_node::getName();
  if (!client.execute("getPid", pid_args, pid) || static_cast<int>(pid[0]) != 1) return -1;
  return static_cast<int>(pid[2]);
}

// utime + stime of a process, seconds.
double cpuSeconds(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::istringstream rest(stat.substr(stat.rfind(')') + 2));  // fields after "(comm)"
  std::string field;
  double ticks = 0.0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14 || i == 15) ticks += std::stod(field);
  }
  return ticks / static_cast<double>(sysconf(_SC_CLK_TCK));
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "audio_latency_probe");
  ros::NodeHandle nh, pnh("~");
  double duration = 30.0;
  std::string manager = "/manager", shm;
  pnh.param("duration", duration, 30.0);
  pnh.param<std::string>("manager", manager, "/manager");
  pnh.param<std::string>("shm", shm, "/binloc_fake_audio");
  ros::Subscriber audio = nh.subscribe("/binloc/audio", 1000, onAudio, ros::TransportHints().tcpNoDelay());
  ros::Subscriber diag = nh.subscribe("/diagnostics", 10, onDiagnostics);
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // Settle: wait for audio, then one more second (the card's start, the first reopen attempts).
  while (ros::ok() && [] {
    std::lock_guard<std::mutex> l(g_mutex);
    return g_chunks == 0;
  }())
    ros::WallDuration(0.1).sleep();
  ros::WallDuration(1.0).sleep();
  const int manager_pid = pidOf(manager);
  binloc_drivers::audio::FakeAudioRingReader card;
  std::string why;
  const int producer_pid = card.open(shm, &why) == 0 ? card.header().producer_pid : -1;
  if (manager_pid < 0 || producer_pid < 0)
    printf("warning: no pid for the manager or the producer (%s)\n", why.c_str());
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_latency_ms.clear();
    g_chunks = g_gaps = 0;
  }
  const double m0 = manager_pid > 0 ? cpuSeconds(manager_pid) : 0.0;
  const double p0 = producer_pid > 0 ? cpuSeconds(producer_pid) : 0.0;
  const ros::WallTime t0 = ros::WallTime::now();
  ros::WallDuration(duration).sleep();
  const double wall = (ros::WallTime::now() - t0).toSec();
  const double m1 = manager_pid > 0 ? cpuSeconds(manager_pid) : 0.0;
  const double p1 = producer_pid > 0 ? cpuSeconds(producer_pid) : 0.0;
  std::unique_lock<std::mutex> lock(g_mutex);
  const std::vector<double> latency_ms = g_latency_ms;
  const uint64_t chunks = g_chunks, gaps = g_gaps;
  const uint32_t xruns = g_xruns_last - g_xruns_first;
  lock.unlock();
  ros::WallDuration(1.1).sleep();  // one more diagnostics period for the nodelet's own figures
  lock.lock();
  if (latency_ms.empty()) {
    printf("audio capture bench: no audio received\n");
    return 1;
  }
  printf("audio capture bench: %s, %.1f s, %llu chunks (%.1f Hz), %llu index gaps, %u xruns\n", g_info.c_str(), wall,
         static_cast<unsigned long long>(chunks), chunks / wall, static_cast<unsigned long long>(gaps), xruns);
  printf("capture -> publish (in the nodelet, last 1000 chunks): p50 %s ms, p99 %s ms\n", g_p50.c_str(), g_p99.c_str());
  printf("capture -> remote subscriber (TCPROS, all chunks): p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
         percentile(latency_ms, 0.5), percentile(latency_ms, 0.99), percentile(latency_ms, 1.0));
  printf(
      "CPU over the window (%% of one core): nodelet manager (capture + probe nodelets) %.2f %%, "
      "fake card producer %.2f %%\n",
      100.0 * (m1 - m0) / wall, 100.0 * (p1 - p0) / wall);
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3)
    printf("machine load average during the run: %.2f (%ld cores)\n", load[0], sysconf(_SC_NPROCESSORS_ONLN));
  return 0;
}

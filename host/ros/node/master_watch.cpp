#include "ros/node/master_watch.hpp"

#include <chrono>
#include <string>
#include <vector>

#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>

namespace esoc::ros1 {
namespace {

constexpr auto kPeriod = std::chrono::seconds(1);

XmlRpc::XmlRpcValue args(std::initializer_list<std::string> values) {
  XmlRpc::XmlRpcValue a;
  a.setSize(static_cast<int>(values.size()));
  int i = 0;
  for (const auto& v : values) a[i++] = v;
  return a;
}

// The master's process id, or 0 when no master answers.
int master_pid() {
  XmlRpc::XmlRpcValue result, payload;
  if (!ros::master::execute("getPid", args({ros::this_node::getName()}), result, payload, false)) return 0;
  return payload.getType() == XmlRpc::XmlRpcValue::TypeInt ? static_cast<int>(payload) : 0;
}

// A call of this node's own slave API; its payload, or an invalid value.
XmlRpc::XmlRpcValue call_self(const std::string& method, XmlRpc::XmlRpcValue a) {
  std::string host;
  uint32_t port = 0;
  XmlRpc::XmlRpcValue result;
  if (!ros::network::splitURI(ros::XMLRPCManager::instance()->getServerURI(), host, port)) return result;
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  if (!client.execute(method.c_str(), a, result) || result.getType() != XmlRpc::XmlRpcValue::TypeArray ||
      result.size() != 3 || static_cast<int>(result[0]) != 1)
    return {};
  return result[2];
}

}  // namespace

MasterWatch::MasterWatch(std::function<void()> readvertise)
    : readvertise_(std::move(readvertise)), thread_([this] { run(); }) {}

MasterWatch::~MasterWatch() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void MasterWatch::run() {
  int known = master_pid();  // the master the node registered with
  std::unique_lock<std::mutex> lock(mutex_);
  while (!wake_.wait_for(lock, kPeriod, [this] { return stopping_; })) {
    lock.unlock();
    const int pid = master_pid();
    if (pid != 0 && known != 0 && pid != known) {
      ROS_WARN("esoc_lam: the master restarted (process %d, was %d): registering the node's topics and services again",
               pid, known);
      register_again();
      ++reconnections_;
    }
    if (pid != 0) known = pid;
    lock.lock();
  }
}

void MasterWatch::register_again() {
  const std::string me = ros::this_node::getName(), api = ros::XMLRPCManager::instance()->getServerURI();
  XmlRpc::XmlRpcValue subscriptions = call_self("getSubscriptions", args({me}));
  for (int i = 0; subscriptions.valid() && i < subscriptions.size(); ++i) {
    const std::string topic = subscriptions[i][0], type = subscriptions[i][1];
    XmlRpc::XmlRpcValue result, publishers;
    if (!ros::master::execute("registerSubscriber", args({me, topic, type, api}), result, publishers, false)) continue;
    XmlRpc::XmlRpcValue update = args({"/master", topic});
    update[2] = publishers;
    call_self("publisherUpdate", update);
  }
  XmlRpc::XmlRpcValue publications = call_self("getPublications", args({me}));
  for (int i = 0; publications.valid() && i < publications.size(); ++i) {
    const std::string topic = publications[i][0], type = publications[i][1];
    XmlRpc::XmlRpcValue result, payload;
    ros::master::execute("registerPublisher", args({me, topic, type, api}), result, payload, false);
  }
  readvertise_();
}

}  // namespace esoc::ros1

/* A controller built on another DDS implementation: Cyclone DDS, from the same
 * IDL (idlc -x final). It sends N requests of a standing double-support wrench
 * to a `forcedist serve` node and waits for their solutions; it prints
 * "answered A of N, optimal O" and exits 0 when every request was answered
 * once and optimally.
 *
 *   cyclone_client DOMAIN PARTITION N
 *
 * Discovery: loopback only, unicast to local peers (as the node's default):
 * see CYCLONEDDS_URI in the test that runs it. */
#include <dds/dds.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "forcedist.h"

#define MAX_WAIT_NS DDS_SECS(20)

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: cyclone_client DOMAIN PARTITION N\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const char* partition[] = {argv[2]};
  const int n = atoi(argv[3]);

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return 2;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_partition(qos, 1, partition);
  const dds_entity_t publisher = dds_create_publisher(participant, qos, NULL);
  const dds_entity_t subscriber = dds_create_subscriber(participant, qos, NULL);
  dds_delete_qos(qos);

  /* The node's QoS: reliable, keep-all, volatile, automatic liveliness of 1 s. */
  qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_MSECS(1000));
  const dds_entity_t requests = dds_create_topic(participant, &forcedist_msg_Request_desc, "forcedist/requests", NULL, NULL);
  const dds_entity_t solutions = dds_create_topic(participant, &forcedist_msg_Solution_desc, "forcedist/solutions", NULL, NULL);
  const dds_entity_t writer = dds_create_writer(publisher, requests, qos, NULL);
  const dds_entity_t reader = dds_create_reader(subscriber, solutions, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0 || reader < 0) return 2;

  /* Wait until the node's reader and writer have matched. */
  dds_set_status_mask(writer, DDS_PUBLICATION_MATCHED_STATUS);
  dds_set_status_mask(reader, DDS_SUBSCRIPTION_MATCHED_STATUS);
  const dds_time_t give_up = dds_time() + MAX_WAIT_NS;
  for (;;) {
    dds_publication_matched_status_t pub;
    dds_subscription_matched_status_t sub;
    dds_get_publication_matched_status(writer, &pub);
    dds_get_subscription_matched_status(reader, &sub);
    if (pub.current_count > 0 && sub.current_count > 0) break;
    if (dds_time() > give_up) {
      fprintf(stderr, "no forcedist node matched\n");
      return 2;
    }
    dds_sleepfor(DDS_MSECS(20));
  }

  int answered = 0, optimal = 0;
  char* seen = calloc((size_t)n + 1, 1);
  void* samples[1] = {NULL};
  dds_sample_info_t info[1];
  forcedist_msg_Solution* solution = forcedist_msg_Solution__alloc();
  samples[0] = solution;
  for (int seq = 1; seq <= n; ++seq) {
    forcedist_msg_Request request;
    memset(&request, 0, sizeof request);
    request.sequence_number = (uint64_t)seq;
    request.stamp_ns = seq;
    request.force[2] = 588.6;
    request.moment[1] = -17.6;
    request.base_orientation[0] = 1;
    if (dds_write(writer, &request) != DDS_RETCODE_OK) return 2;
  }
  while (answered < n && dds_time() < give_up) {
    const int got = dds_take(reader, samples, info, 1, 1);
    if (got <= 0) {
      dds_sleepfor(DDS_MSECS(1));
      continue;
    }
    if (!info[0].valid_data) continue;
    const uint64_t seq = solution->sequence_number;
    if (seq >= 1 && seq <= (uint64_t)n && !seen[seq]) {
      seen[seq] = 1;
      ++answered;
      if (strcmp(solution->status, "optimal") == 0) ++optimal;
    }
  }
  printf("answered %d of %d, optimal %d\n", answered, n, optimal);
  forcedist_msg_Solution_free(solution, DDS_FREE_ALL);
  free(seen);
  dds_delete(participant);
  return answered == n && optimal == n ? 0 : 1;
}

// The coordinator of a farm (farm.h): hands tasks out one at a time to whichever worker is free, local or
// remote, and journals each result as it arrives.
#include "seahop/parallel/farm.h"

#include <deque>
#include <stdexcept>
#include <utility>

namespace seahop::parallel {

std::vector<std::string> run_farm(const FarmTasks& tasks, JournalFile& journal, const FarmOptions& opt,
                                  RemoteWorkers* remote) {
  const int n = tasks.n;
  std::vector<std::string> results(n);
  std::vector<bool> have(n, false);
  int done = 0;
  for (size_t k = 0; k < journal.done().size(); ++k) {
    const int i = journal.done_indices()[k];
    results[i] = journal.done()[k].dump();
    have[i] = true;
    ++done;
  }
  std::deque<int> pending;
  for (int i = 0; i < n; ++i)
    if (!have[i]) pending.push_back(i);

  LocalWorkers local(tasks, opt.threads);
  std::deque<int> free_remote;  // one entry per free remote slot (worker id)
  auto record = [&](int i, std::string&& line) {
    if (i < 0 || i >= n || have[i]) return;  // a late duplicate of a task run again
    journal.append(line);
    results[i] = std::move(line);
    have[i] = true;
    ++done;
    if (opt.on_result) opt.on_result(done, n, i, results[i]);
  };
  while (done < n) {
    if (opt.interrupted && opt.interrupted()) {
      local.abandon();
      return results;
    }
    while (!pending.empty() && local.busy() < opt.threads) {
      local.give(pending.front());
      pending.pop_front();
    }
    if (remote) {
      for (RemoteWorkers::Event e = remote->poll(); e.kind != RemoteWorkers::Event::none; e = remote->poll()) {
        if (e.kind == RemoteWorkers::Event::free_slot) free_remote.push_back(e.worker);
        else if (e.kind == RemoteWorkers::Event::finished) record(e.index, std::move(e.line));
        else if (e.kind == RemoteWorkers::Event::lost && e.index >= 0 && e.index < n && !have[e.index])
          pending.push_front(e.index);  // re-queued first: it was handed out earliest
      }
      while (!pending.empty() && !free_remote.empty()) {
        remote->assign(free_remote.front(), pending.front());
        free_remote.pop_front();
        pending.pop_front();
      }
    }
    int index = -1;
    std::string line;
    bool any = false;
    while (local.take(&index, &line)) {
      record(index, std::move(line));
      any = true;
    }
    if (opt.threads == 0 && remote && !remote->any_alive())
      throw std::runtime_error("every " + tasks.name + " worker was lost; rerun with --resume");
    if (!any && done < n) local.wait(remote ? 0.002 : 0.05);
  }
  if (remote) remote->finish();
  return results;
}

}  // namespace seahop::parallel

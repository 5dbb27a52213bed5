#pragma once
// Waiting on the GUI thread for a session's signal (a job's end), at most `timeoutMs`: the events
// keep flowing meanwhile, so the job's queued wake-ups are delivered. For tests and scripted runs.
#include <QEventLoop>
#include <QObject>
#include <QTimer>

namespace semgrasp::app {

template <class Sender, class Signal>
void waitForSignal(const Sender* sender, Signal signal, int timeoutMs) {
  QEventLoop loop;
  QObject::connect(sender, signal, &loop, &QEventLoop::quit);
  QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
  loop.exec();
}

}  // namespace semgrasp::app

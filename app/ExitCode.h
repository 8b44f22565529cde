#pragma once
// What a headless run's exit code says (README, "Headless runs").

namespace vgr::app {

enum ExitCode : int {
    kExitFinished = 0,      // the run did what was asked: tracked for the duration, reached the
                            // contour's end by the truth, completed the step test, recorded
    kExitStopped = 1,       // it ran, but a fault or a loss stopped it, or the task was not done
    kExitBadInput = 2,      // bad options, scene, cell or gain files: nothing ran
    kExitDriverFailed = 3,  // a driver could not be started
    kExitOutputFailed = 4,  // the report or the recording could not be written
};

// What each code means, for the man page (and the README's table says the same).
struct ExitCodeMeaning {
    int code;
    const char* meaning;
};
inline constexpr ExitCodeMeaning kExitCodeMeanings[] = {
    {kExitFinished,
     "Finished as asked: tracked for the whole duration, reached the contour's end, completed "
     "the step test, recorded, or perceived every frame of a playback."},
    {kExitStopped,
     "Stopped: a fault or a target loss stopped the run, the task was not done, or a playback "
     "had damaged frames."},
    {kExitBadInput, "Bad input: an option, scene, cell or gain file is wrong; nothing ran."},
    {kExitDriverFailed, "A driver could not be started."},
    {kExitOutputFailed, "The report or the recording could not be written."},
};

}  // namespace vgr::app

<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
<context>
    <name>AutotunePanel</name>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="21"/>
        <source>The axis to identify with a relay experiment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="22"/>
        <source>Auto-tune</source>
        <translation>Auto-Tuning</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="23"/>
        <source>Run a relay experiment on this axis (the robot oscillates a little around the current target) and propose gains</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="28"/>
        <source>Progress of the relay experiment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="29"/>
        <source>No auto-tune run yet</source>
        <translation>Noch kein Auto-Tuning gelaufen</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="31"/>
        <source>Ultimate gain Ku and period Tu found by the relay, and the gains proposed from them; the dotted curve in the chart is their predicted step response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="34"/>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="36"/>
        <source>Put the proposed gains into the table and the running loop</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="62"/>
        <source>Relay experiment on %1 running…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="65"/>
        <source>Auto-tune of %1 failed: %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="72"/>
        <source>%1: Ku = %2, Tu = %3 s  →  proposed Kp %4, Ki %5, Kd %6</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>CloudView</name>
    <message>
        <location filename="../ui/CloudView.cpp" line="18"/>
        <source>Point cloud, coloured by depth; target points in magenta, its plane and normal in yellow, the contour path in green. Left drag: rotate; right drag or wheel: zoom; middle drag or Shift + left drag: pan.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="26"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="27"/>
        <source>Look at the whole cloud again from behind the camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="71"/>
        <source>No point cloud yet</source>
        <translation>Noch keine Punktwolke</translation>
    </message>
</context>
<context>
    <name>DriverDialog</name>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="21"/>
        <source>Simulated cell — default scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="22"/>
        <source>Simulated cell — scene %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="24"/>
        <source>Playback of recording %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="25"/>
        <source>ABB robot over EGM at %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="26"/>
        <source>Stereo camera %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="32"/>
        <source>Connect to a cell</source>
        <translation>Mit einer Zelle verbinden</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="34"/>
        <source>Choose the cell to connect to:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="36"/>
        <source>Drivers this build offers. The simulated cell needs no hardware</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="48"/>
        <source>or type a driver URI, e.g. sim:/path/scene.json</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="49"/>
        <source>sim:NAME_OR_FILE, playback:DIR, egm:HOST:PORT. Overrides the list when not empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="52"/>
        <source>Scene file…</source>
        <translation>Szenendatei…</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="53"/>
        <source>Pick a scene JSON file for the simulated cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="63"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="66"/>
        <source>Will connect to: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="85"/>
        <source>Scene file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="86"/>
        <source>Scenes (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>GainTable</name>
    <message>
        <location filename="../ui/GainTable.cpp" line="36"/>
        <source>Kp</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="36"/>
        <source>Ki</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="36"/>
        <source>Kd</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="36"/>
        <source>D filter (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Output limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Rate limit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="39"/>
        <source>Proportional gain: command per unit of error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="40"/>
        <source>Integral gain: removes steady-state error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="41"/>
        <source>Derivative gain: damps transients</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="42"/>
        <source>Time constant of the low-pass filter on the measured derivative, seconds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="43"/>
        <source>Largest command: mm/s for x, y, z; deg/s for roll, pitch, yaw; 0 = none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="44"/>
        <source>Largest change of the command per second: mm/s² or deg/s²; 0 = none</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="50"/>
        <source>mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="50"/>
        <source>deg</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="56"/>
        <source>Gains of the six loops. Double-click a cell to edit; the change applies to the running loops at once</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ImageView</name>
    <message>
        <location filename="../ui/ImageView.cpp" line="33"/>
        <source>Left image. Click to pick. Wheel: zoom about the cursor; right or middle drag: pan; right double-click: fit the whole image.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="128"/>
        <source>No image from the camera yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="157"/>
        <source>%1 %</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="229"/>
        <source>#%1  %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="247"/>
        <source>End</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="252"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
</context>
<context>
    <name>LoopStatusBar</name>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="15"/>
        <source>disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="16"/>
        <source>idle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="17"/>
        <source>moving</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="18"/>
        <source>fault</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="26"/>
        <source>Frames per second delivered by the camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="26"/>
        <source>Camera 000.0 fps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="27"/>
        <source>Time perception took for the newest frame</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="28"/>
        <source>Perception 000.0 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="29"/>
        <source>Control loop rate and its jitter (standard deviation of the period)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="30"/>
        <source>Control 0000.0 Hz ± 00.00 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="31"/>
        <source>From image capture to the robot command computed from it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="32"/>
        <source>Latency 0000 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="33"/>
        <source>Robot link health and robot mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="33"/>
        <source>Robot: link DOWN, disconnected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="34"/>
        <source>Commands limited by the safety limits, and ticks the watchdog held because the observation or robot state was stale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="36"/>
        <source>Clamped 000000 · Holds 000000</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="50"/>
        <source>Camera %1 fps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="52"/>
        <source>Perception %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="53"/>
        <source>Control %1 Hz ± %2 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="57"/>
        <source>Latency %1 ms</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="60"/>
        <source>Robot: link %1, %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="61"/>
        <source>OK</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="61"/>
        <source>DOWN</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="63"/>
        <source>Clamped %1 · Holds %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>MainWindow</name>
    <message>
        <location filename="../ui/MainWindow.cpp" line="40"/>
        <source>VGR Operator</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="60"/>
        <location filename="../ui/MainWindow.cpp" line="76"/>
        <source>Point cloud</source>
        <translation>Punktwolke</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="61"/>
        <source>Tuning</source>
        <translation>Reglereinstellung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="62"/>
        <source>The measured cloud, the target and the contour path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="63"/>
        <source>Gains, relay auto-tune and step tests (Ctrl+T)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="77"/>
        <source>Ctrl+L</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="79"/>
        <source>Tuning panel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="80"/>
        <source>Ctrl+T</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="97"/>
        <location filename="../ui/MainWindow.cpp" line="101"/>
        <source>Click the contour start point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="102"/>
        <source>Click to move the nearer point, or press Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="104"/>
        <location filename="../ui/MainWindow.cpp" line="143"/>
        <source>Click the target to track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="107"/>
        <source>Set up the step test in the tuning panel, then press Start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="114"/>
        <source>Drag on the image to move the plate; untoggle to pick again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="149"/>
        <source>Overlays</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="158"/>
        <source>Band-pass mask</source>
        <translation>Bandpass-Maske</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="158"/>
        <source>Show the pixels inside the height band around the target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="159"/>
        <source>Ctrl+1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="160"/>
        <source>Candidates</source>
        <translation>Kandidaten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="160"/>
        <source>Show every candidate blob with its id, score and why the chosen one won</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="162"/>
        <source>Ctrl+2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="163"/>
        <source>Prediction</source>
        <translation>Vorhersage</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="163"/>
        <source>Show where the target is predicted while it is not seen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="164"/>
        <source>Ctrl+3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="165"/>
        <source>Axes</source>
        <translation>Achsen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="165"/>
        <source>Show the measured major (orange) and minor (blue) axes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="165"/>
        <source>Ctrl+4</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="183"/>
        <source>Fit image</source>
        <translation>Bild einpassen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="184"/>
        <source>Ctrl+0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="185"/>
        <source>Show the whole image again (Ctrl+0)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="187"/>
        <source>Reset cloud view</source>
        <translation>Wolkenansicht zurücksetzen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="188"/>
        <source>Look at the whole cloud again from behind the camera</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="193"/>
        <source>&amp;Cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="194"/>
        <source>&amp;Connect to…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="195"/>
        <source>Ctrl+K</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="196"/>
        <source>Choose the camera and robot drivers (simulated cell or real)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="199"/>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="202"/>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="203"/>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="204"/>
        <source>&amp;Keys and mouse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="207"/>
        <source>Keys and mouse</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="208"/>
        <source>Esc or Space: STOP (anywhere, always)
Image: left click picks; wheel zooms; right or middle drag pans; right double-click or Ctrl+0 fits
Cloud: left drag rotates; right drag or wheel zooms; middle or Shift+left drag pans
Ctrl+1..4: band-pass mask, candidates, prediction, axes
Ctrl+L: point cloud; Ctrl+T: tuning panel; Ctrl+K: connect to another cell</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="229"/>
        <source>not connected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="290"/>
        <source>Target selected at (%1, %2): tracking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="291"/>
        <source>Target selected at (%1, %2): press Start to track</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="300"/>
        <source>Step mode: clicks do nothing; use Track or Contour to pick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="311"/>
        <source>Start set; click the end point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="316"/>
        <source>Path set; press Start to run it, or click to move the nearer point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="322"/>
        <source>Start point moved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="322"/>
        <source>End point moved</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="333"/>
        <source>Click the target in the image first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="340"/>
        <source>Pick the start and the end point first</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="354"/>
        <source>STOP sent</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>ModeBar</name>
    <message>
        <location filename="../ui/ModeBar.cpp" line="14"/>
        <source>Idle</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="15"/>
        <source>Tracking</source>
        <translation>Verfolgung</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="16"/>
        <source>Target lost</source>
        <translation>Ziel verloren</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="17"/>
        <source>Contour: approaching start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="18"/>
        <source>Contour running</source>
        <translation>Kontur läuft</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="19"/>
        <location filename="../ui/ModeBar.cpp" line="58"/>
        <source>Step test</source>
        <translation>Sprungtest</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="20"/>
        <source>Auto-tune</source>
        <translation>Auto-Tuning</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="21"/>
        <source>FAULT</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="23"/>
        <source>Unknown</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="52"/>
        <source>Track</source>
        <translation>Verfolgen</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="53"/>
        <source>A click on the image selects the target (height sampled in a 5×5 window) and the robot follows it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="55"/>
        <source>Contour</source>
        <translation>Kontur</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="56"/>
        <source>The first click sets the start point, the second the end point; later clicks move the nearer point. Start runs the path</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="59"/>
        <source>Start runs the step test set up in the tuning panel; the other axes are held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="76"/>
        <source>Start on click</source>
        <translation>Start bei Klick</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="77"/>
        <source>Checked: tracking starts as soon as the target is clicked (as in the paper). Unchecked: a click only selects; Start begins tracking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="85"/>
        <source>Clear points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="86"/>
        <source>Forget the contour start and end points and pick them again</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="92"/>
        <source>Move plate</source>
        <translation>Platte verschieben</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="95"/>
        <source>Simulated cell: drag on the image to move the hand-held target, as the operator moved the Perspex plate in the paper</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="100"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="111"/>
        <source>What the cell is doing now, and why when it is not</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="114"/>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="117"/>
        <source>Stop the robot now (Esc or Space). Always available</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="141"/>
        <source>Start tracking the selected target</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="144"/>
        <source>Run the contour from the start point to the end point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="147"/>
        <source>Run the step test set up in the tuning panel</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>StepChart</name>
    <message>
        <location filename="../ui/StepChart.cpp" line="35"/>
        <source>time since step (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="38"/>
        <source>mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="45"/>
        <source>Set point (dashed) and measured response of step tests. Earlier runs stay until Clear</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="69"/>
        <source>#%1 %2 set point</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="71"/>
        <source>#%1 %2 response</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="83"/>
        <source>predicted (auto-tune)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>StepTestPanel</name>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="36"/>
        <source>The axis that gets the step; the other five are held</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="40"/>
        <source>Size of the step: mm for x, y, z; degrees for roll, pitch, yaw</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="44"/>
        <source> s</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="46"/>
        <source>How long the response is recorded after the step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="47"/>
        <source>Run step</source>
        <translation>Sprung starten</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="48"/>
        <source>Run the step test on the connected robot</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="49"/>
        <source>Clear</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="50"/>
        <source>Remove all runs from the chart and the table</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="51"/>
        <source>CSV…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="52"/>
        <source>Save the selected run (or the last one) as CSV</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="53"/>
        <source>PNG…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="54"/>
        <source>Save the chart as a PNG image</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="55"/>
        <location filename="../ui/StepTestPanel.cpp" line="73"/>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="57"/>
        <location filename="../ui/StepTestPanel.cpp" line="73"/>
        <source>Step</source>
        <translation>Sprung</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="59"/>
        <source>for</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="73"/>
        <source>Run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="73"/>
        <source>Rise (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="74"/>
        <source>Overshoot (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="74"/>
        <source>Settling (s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="75"/>
        <source>SS error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="75"/>
        <source>IAE</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="82"/>
        <source>Metrics of completed runs: rise time 10–90 %, overshoot beyond the set point, settling into a 2 % band, steady-state error over the last 10 % of the record, integral of absolute error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="109"/>
        <source> mm</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="109"/>
        <source> °</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="117"/>
        <source>A step of 0 measures nothing: set an amplitude</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="148"/>
        <source>no rise</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="155"/>
        <source>The response never passed 10 % and 90 % of the step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="190"/>
        <source>No step run to export yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="195"/>
        <source>Export step run</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="196"/>
        <source>CSV files (*.csv)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="200"/>
        <location filename="../ui/StepTestPanel.cpp" line="210"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="205"/>
        <source>Save chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="206"/>
        <source>PNG images (*.png)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="210"/>
        <source>Could not write %1</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>TuningPanel</name>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="30"/>
        <source>Gains of the six loops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="35"/>
        <source>Built-in profiles; &quot;paper&quot; holds the gains of the reference paper (Kp 0.2, Ki 0.001, Kd 0.11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="37"/>
        <source>Use</source>
        <translation>Verwenden</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="38"/>
        <source>Load the chosen built-in profile into the running loops</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="39"/>
        <source>Load…</source>
        <translation>Laden…</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="40"/>
        <source>Load a gain profile from a JSON file</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="41"/>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="42"/>
        <source>Save the gains in the table as a JSON profile (written atomically)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="49"/>
        <source>The profile the table shows, and whether it was edited</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="53"/>
        <source>Relay auto-tune</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="63"/>
        <source>Step test</source>
        <translation>Sprungtest</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="70"/>
        <source>Profile: %1 (edited)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="90"/>
        <source>Profile: %1 (auto-tuned)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="98"/>
        <source>Profile: %1, loops at %2 Hz</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="121"/>
        <source>Loaded %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="132"/>
        <source>Saved %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="140"/>
        <source>Load gain profile</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="142"/>
        <location filename="../ui/TuningPanel.cpp" line="153"/>
        <source>Gain profiles (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="152"/>
        <source>Save gain profile</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>

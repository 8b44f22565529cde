<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de">
<context>
    <name>CommandLine</name>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="14"/>
        <source>Window</source>
        <translation>Fenster</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="15"/>
        <source>Headless runs</source>
        <translation>Läufe ohne Fenster</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="16"/>
        <source>Cell and drivers</source>
        <translation>Zelle und Treiber</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="17"/>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="18"/>
        <source>Information</source>
        <translation>Information</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="22"/>
        <source>Run without a window, on the simulated cell (or over a recording with --driver playback:DIR).</source>
        <translation>Ohne Fenster laufen, auf der simulierten Zelle (oder über einer Aufzeichnung mit --driver playback:DIR).</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="23"/>
        <source>Print the built-in scene names and exit.</source>
        <translation>Die Namen der eingebauten Szenen ausgeben und beenden.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="24"/>
        <source>Print this help as a man page (roff) and exit.</source>
        <translation>Diese Hilfe als Manpage (roff) ausgeben und beenden.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="25"/>
        <source>Built-in scene name or scene JSON file.</source>
        <translation>Name einer eingebauten Szene oder Szenen-JSON-Datei.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="26"/>
        <source>Cell file (JSON; resources/cells/README.md) or built-in cell name: the camera and robot drivers, mount, limits, gains and perception settings of the cell.</source>
        <translation>Zellendatei (JSON; resources/cells/README.md) oder Name einer eingebauten Zelle: Kamera- und Robotertreiber, Montage, Grenzwerte, Reglerparameter und Bildverarbeitungseinstellungen der Zelle.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="27"/>
        <source>Driver URI: sim, sim:SCENE, playback:DIR, stereo:SOURCE (README).</source>
        <translation>Treiber-URI: sim, sim:SCENE, playback:DIR, stereo:SOURCE (README).</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="28"/>
        <source>Robot driver URI: egm:HOST:PORT (ABB EGM; HOST is the controller, PORT the local UDP port). The simulated camera then renders from the pose that robot reports.</source>
        <translation>Robotertreiber-URI: egm:HOST:PORT (ABB EGM; HOST ist die Steuerung, PORT der lokale UDP-Port). Die simulierte Kamera rendert dann aus der Pose, die dieser Roboter meldet.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="29"/>
        <source>Camera mount (flange -&gt; left camera) from a hand-eye calibration YAML.</source>
        <translation>Kameramontage (Flansch -&gt; linke Kamera) aus einer YAML-Datei der Hand-Auge-Kalibrierung.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="30"/>
        <source>Gain profile: built-in name or JSON file.</source>
        <translation>Reglerprofil: eingebauter Name oder JSON-Datei.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="31"/>
        <source>Headless: run in real time, the simulated arm and camera on their own threads, as a run with --robot is (the figures to compare it with), instead of in lockstep.</source>
        <translation>Ohne Fenster: in Echtzeit laufen, simulierter Arm und Kamera in eigenen Threads, wie ein Lauf mit --robot (die Vergleichswerte dazu), statt im Gleichschritt.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="32"/>
        <source>Headless and real time: run the threaded runtime (tracker and control threads) for S seconds tracking the scene&apos;s target, then print and report memory, frames, control ticks, tick jitter and latencies.</source>
        <translation>Ohne Fenster und in Echtzeit: die Laufzeit mit Threads (Tracker- und Regel-Thread) S Sekunden lang das Zielobjekt der Szene verfolgen lassen, dann Speicher, Bilder, Regeltakte, Taktjitter und Latenzen ausgeben und berichten.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="33"/>
        <source>Headless mode: track, contour, step or watch.</source>
        <translation>Modus ohne Fenster: track, contour, step oder watch.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="34"/>
        <source>Simulated seconds to run (headless).</source>
        <translation>Simulierte Laufzeit in Sekunden (ohne Fenster).</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="35"/>
        <source>Random seed of the simulated cell.</source>
        <translation>Zufalls-Seed der simulierten Zelle.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="36"/>
        <source>Speed of the scene&apos;s moving target.</source>
        <translation>Geschwindigkeit des bewegten Zielobjekts der Szene.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="37"/>
        <source>Write the run&apos;s JSON report to FILE.</source>
        <translation>Den JSON-Bericht des Laufs nach FILE schreiben.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="38"/>
        <source>Record the frames seen into a new folder DIR.</source>
        <translation>Die gesehenen Bilder in einen neuen Ordner DIR aufzeichnen.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="39"/>
        <source>Track this scene object instead of the default.</source>
        <translation>Dieses Objekt der Szene statt des voreingestellten verfolgen.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="40"/>
        <source>Step test axis: x y z roll pitch yaw.</source>
        <translation>Achse des Sprungtests: x y z roll pitch yaw.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="41"/>
        <source>Step amplitude, mm (x y z) or degrees.</source>
        <translation>Sprunghöhe, mm (x y z) oder Grad.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="42"/>
        <source>Set distance camera to target, mm.</source>
        <translation>Abstand Kamera zu Zielobjekt, mm.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="43"/>
        <source>Contour start and end pixels.</source>
        <translation>Start- und Endpixel der Kontur.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="44"/>
        <source>Click the image at pixel X,Y (the window; headless, the first frame of a playback).</source>
        <translation>Das Bild am Pixel X,Y anklicken (im Fenster; ohne Fenster im ersten Bild einer Wiedergabe).</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="45"/>
        <source>Save the window to FILE (PNG) when --quit-after ends the run.</source>
        <translation>Das Fenster als FILE (PNG) speichern, wenn --quit-after den Lauf beendet.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="46"/>
        <source>Close the window after S seconds.</source>
        <translation>Das Fenster nach S Sekunden schließen.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="47"/>
        <source>Language of the window and of this help: en, de or zh_CN (a translation in share/vgr-operator/translations counts too). Default: the choice in View &gt; Language, else the system&apos;s.</source>
        <translation>Sprache des Fensters und dieser Hilfe: en, de oder zh_CN (eine Übersetzung in share/vgr-operator/translations zählt ebenfalls). Standard: die Wahl unter Ansicht &gt; Sprache, sonst die des Systems.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="48"/>
        <source>Calibrate the stereo pair from the board images in DIR (left-NNNN.png and right-NNNN.png, or sub-folders left/ and right/), then exit. Needs --board, --square and --output.</source>
        <translation>Das Stereopaar aus den Board-Bildern in DIR kalibrieren (left-NNNN.png und right-NNNN.png oder Unterordner left/ und right/), dann beenden. Benötigt --board, --square und --output.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="49"/>
        <source>Calibrate the camera mount (flange -&gt; left camera) on the simulated cell of --scenario: visit the generated poses, solve with all five methods, write the mount YAML that --camera-mount reads, then exit. Needs --board, --square and --output.</source>
        <translation>Die Kameramontage (Flansch -&gt; linke Kamera) auf der simulierten Zelle von --scenario kalibrieren: die erzeugten Posen anfahren, mit allen fünf Verfahren lösen, die Montage-YAML schreiben, die --camera-mount liest, dann beenden. Benötigt --board, --square und --output.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="50"/>
        <source>Calibration board: inner corners (chessboard) or squares (ChArUco), e.g. 9x6.</source>
        <translation>Kalibrierboard: innere Ecken (Schachbrett) oder Felder (ChArUco), z. B. 9x6.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="51"/>
        <source>Side of the board&apos;s squares.</source>
        <translation>Seitenlänge der Felder des Boards.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="52"/>
        <source>The board is a ChArUco board (DICT_5X5_100) with markers this big.</source>
        <translation>Das Board ist ein ChArUco-Board (DICT_5X5_100) mit Markern dieser Größe.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="53"/>
        <source>Calibration YAML file to write.</source>
        <translation>Zu schreibende Kalibrier-YAML-Datei.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="54"/>
        <source>Keep K1, D1, K2, D2 of this calibration file; solve R and T only.</source>
        <translation>K1, D1, K2, D2 dieser Kalibrierdatei behalten; nur R und T bestimmen.</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="55"/>
        <source>Hand-eye: the left camera of this stereo calibration (else calibrated anew).</source>
        <translation>Hand-Auge: die linke Kamera dieser Stereokalibrierung (sonst neu kalibriert).</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="56"/>
        <source>Hand-eye: poses to visit, 12 to 20 (16).</source>
        <translation>Hand-Auge: anzufahrende Posen, 12 bis 20 (16).</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="97"/>
        <source>Operator application for a vision-guided robot: a stereo camera on the flange of a 6-axis arm tracks a clicked target or follows a surface contour.
Without options it opens the operator window on the simulated cell.</source>
        <translation>Bedienprogramm für einen bildgeführten Roboter: eine Stereokamera am Flansch eines 6-Achs-Arms verfolgt ein angeklicktes Zielobjekt oder fährt eine Oberflächenkontur ab.
Ohne Optionen öffnet es das Bedienfenster auf der simulierten Zelle.</translation>
    </message>
</context>
<context>
    <name>GuiMain</name>
    <message>
        <location filename="../app/GuiMain.cpp" line="103"/>
        <source>%1

Opening the simulated cell instead.</source>
        <translation>%1

Stattdessen wird die simulierte Zelle geöffnet.</translation>
    </message>
</context>
<context>
    <name>LanguageMenu</name>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="16"/>
        <source>The new language is used when vgr-operator starts again.</source>
        <translation>Die neue Sprache gilt beim nächsten Start von vgr-operator.</translation>
    </message>
</context>
<context>
    <name>ObservationView</name>
    <message>
        <location filename="../ui/ObservationView.cpp" line="73"/>
        <source>position predicted: target hidden</source>
        <translation>Position vorhergesagt: Zielobjekt verdeckt</translation>
    </message>
    <message>
        <location filename="../ui/ObservationView.cpp" line="80"/>
        <source>%1 predicted</source>
        <translation>%1 vorhergesagt</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/CellMenu.cpp" line="14"/>
        <source>Cell files (*.json)</source>
        <translation>Zellendateien (*.json)</translation>
    </message>
</context>
<context>
    <name>SelectionFeedback</name>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="15"/>
        <source>Selecting the target at (%1, %2)…</source>
        <translation>Wähle das Zielobjekt bei (%1, %2)…</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="31"/>
        <source>No answer to the click at %1: no new camera frame came</source>
        <translation>Keine Antwort auf den Klick bei %1: kein neues Kamerabild gekommen</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="35"/>
        <source>Target selected at %1: tracking</source>
        <translation>Zielobjekt bei %1 gewählt: Verfolgung</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="39"/>
        <source>Target selected at %1: press Start to track</source>
        <translation>Zielobjekt bei %1 gewählt: Start drücken zum Verfolgen</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="46"/>
        <source>Target selected at %1, but the robot is not tracking: %2</source>
        <translation>Zielobjekt bei %1 gewählt, aber der Roboter verfolgt nicht: %2</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="57"/>
        <source>Nothing selected at %1</source>
        <translation>Nichts gewählt bei %1</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="58"/>
        <source>Nothing selected at %1: %2</source>
        <translation>Nichts gewählt bei %1: %2</translation>
    </message>
</context>
<context>
    <name>vgr::app::StereoTabBinding</name>
    <message>
        <location filename="../app/StereoTabBinding.cpp" line="57"/>
        <source>This cell was read from no cell file: Cell → Save writes it whole, with these parameters.</source>
        <translation>Diese Zelle stammt aus keiner Zelldatei: Zelle → Speichern schreibt sie ganz, mit diesen Parametern.</translation>
    </message>
</context>
<context>
    <name>vgr::ui::AutotunePanel</name>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="21"/>
        <source>The axis to identify with a relay experiment</source>
        <translation>Die Achse, die mit einem Relaisversuch identifiziert wird</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="22"/>
        <source>Auto-tune</source>
        <translation>Auto-Tuning</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="24"/>
        <source>Run a relay experiment on this axis (the robot oscillates a little around the current target) and propose gains</source>
        <translation>Auf dieser Achse einen Relaisversuch fahren (der Roboter schwingt leicht um das aktuelle Zielobjekt) und Reglerparameter vorschlagen</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="29"/>
        <source>Progress of the relay experiment</source>
        <translation>Fortschritt des Relaisversuchs</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="30"/>
        <source>No auto-tune run yet</source>
        <translation>Noch kein Auto-Tuning gelaufen</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="33"/>
        <source>Ultimate gain Ku and period Tu found by the relay, and the gains proposed from them; the dotted curve in the chart is their predicted step response</source>
        <translation>Kritische Verstärkung Ku und Periode Tu aus dem Relaisversuch und die daraus vorgeschlagenen Parameter; die gepunktete Kurve im Diagramm ist ihre vorhergesagte Sprungantwort</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="36"/>
        <source>Apply</source>
        <translation>Übernehmen</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="38"/>
        <source>Put the proposed gains into the table and the running loop</source>
        <translation>Die vorgeschlagenen Parameter in die Tabelle und den laufenden Regelkreis übernehmen</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="63"/>
        <source>Relay experiment on %1 running…</source>
        <translation>Relaisversuch auf %1 läuft…</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="67"/>
        <source>Auto-tune of %1 failed: %2</source>
        <translation>Auto-Tuning von %1 fehlgeschlagen: %2</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="73"/>
        <source>%1: Ku = %2, Tu = %3 s  →  proposed Kp %4, Ki %5, Kd %6</source>
        <translation>%1: Ku = %2, Tu = %3 s  →  Vorschlag Kp %4, Ki %5, Kd %6</translation>
    </message>
</context>
<context>
    <name>vgr::ui::CalibrationBoardEditor</name>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="25"/>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="30"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="26"/>
        <source>ChArUco, markers</source>
        <translation>ChArUco, Marker</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="27"/>
        <source>A ChArUco board (DICT_5X5_100), counted by its squares</source>
        <translation>Ein ChArUco-Board (DICT_5X5_100), gezählt nach seinen Feldern</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="31"/>
        <source>Board</source>
        <translation>Board</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="35"/>
        <source>squares of</source>
        <translation>Felder à</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="41"/>
        <source>A chessboard is counted by its inner corners (e.g. 9×6), a ChArUco board by its squares</source>
        <translation>Ein Schachbrett wird nach seinen inneren Ecken gezählt (z. B. 9×6), ein ChArUco-Board nach seinen Feldern</translation>
    </message>
</context>
<context>
    <name>vgr::ui::CellMenu</name>
    <message>
        <location filename="../ui/CellMenu.cpp" line="29"/>
        <source>&amp;Open cell…</source>
        <translation>Zelle ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="32"/>
        <source>Open a cell file: its drivers, mount, limits, gains and perception</source>
        <translation>Eine Zellendatei öffnen: Treiber, Montage, Grenzwerte, Reglerparameter und Bildverarbeitung</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="34"/>
        <source>Open &amp;recent</source>
        <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="36"/>
        <source>&amp;Save cell</source>
        <translation>Zelle &amp;speichern</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="39"/>
        <source>Save the cell with the gains and settings in use into its file</source>
        <translation>Die Zelle mit den aktuellen Reglerparametern und Einstellungen in ihre Datei speichern</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="46"/>
        <source>Save cell &amp;as…</source>
        <translation>Zelle speichern &amp;unter…</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="66"/>
        <source>Cell not saved: %1</source>
        <translation>Zelle nicht gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="67"/>
        <location filename="../ui/CellMenu.cpp" line="86"/>
        <source>Save cell</source>
        <translation>Zelle speichern</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="72"/>
        <source>Cell saved to %1</source>
        <translation>Zelle gespeichert in %1</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="76"/>
        <source>Open cell</source>
        <translation>Zelle öffnen</translation>
    </message>
</context>
<context>
    <name>vgr::ui::CloudView</name>
    <message>
        <location filename="../ui/CloudView.cpp" line="19"/>
        <source>Point cloud, coloured by depth; target points in magenta, its plane and normal in yellow, the contour path in green. Left drag: rotate; right drag or wheel: zoom; middle drag or Shift + left drag: pan.</source>
        <translation>Punktwolke, nach Tiefe eingefärbt; Punkte des Zielobjekts magenta, seine Ebene und Normale gelb, der Konturpfad grün. Linke Maustaste ziehen: drehen; rechte Maustaste ziehen oder Mausrad: zoomen; mittlere Maustaste oder Umschalt + linke Maustaste ziehen: verschieben.</translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="27"/>
        <source>Reset view</source>
        <translation>Ansicht zurücksetzen</translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="28"/>
        <source>Look at the whole cloud again from behind the camera</source>
        <translation>Die ganze Wolke wieder von hinter der Kamera betrachten</translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="89"/>
        <source>No point cloud yet</source>
        <translation>Noch keine Punktwolke</translation>
    </message>
</context>
<context>
    <name>vgr::ui::CoverageBars</name>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="15"/>
        <source>X</source>
        <translation>X</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="15"/>
        <source>Y</source>
        <translation>Y</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="15"/>
        <source>Size</source>
        <translation>Größe</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="15"/>
        <source>Skew</source>
        <translation>Neigung</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="16"/>
        <source>Where the board has been across the image</source>
        <translation>Wo das Board quer über das Bild schon war</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="17"/>
        <source>Where the board has been down the image</source>
        <translation>Wo das Board das Bild hinunter schon war</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="18"/>
        <source>How much of the image the board has filled, near and far</source>
        <translation>Wie viel des Bildes das Board ausgefüllt hat, nah und fern</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="19"/>
        <source>How far the board has been tilted from facing the camera</source>
        <translation>Wie weit das Board aus der Frontalansicht zur Kamera geneigt war</translation>
    </message>
</context>
<context>
    <name>vgr::ui::DriverDialog</name>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="22"/>
        <source>Cell file %1</source>
        <translation>Zellendatei %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="23"/>
        <source>Built-in cell %1 (simulated camera and arm)</source>
        <translation>Eingebaute Zelle %1 (simulierte Kamera und simulierter Arm)</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="25"/>
        <source>Simulated cell — default scene</source>
        <translation>Simulierte Zelle — Standardszene</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="26"/>
        <source>Simulated cell — scene %1</source>
        <translation>Simulierte Zelle — Szene %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="28"/>
        <source>Playback of recording %1</source>
        <translation>Wiedergabe der Aufzeichnung %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="29"/>
        <source>ABB robot over EGM at %1</source>
        <translation>ABB-Roboter über EGM an %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="30"/>
        <source>Stereo camera %1</source>
        <translation>Stereokamera %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="36"/>
        <source>Connect to a cell</source>
        <translation>Mit einer Zelle verbinden</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="38"/>
        <source>Choose the cell to connect to:</source>
        <translation>Zelle zum Verbinden wählen:</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="40"/>
        <source>Drivers this build offers. The simulated cell needs no hardware</source>
        <translation>Treiber, die dieser Build anbietet. Die simulierte Zelle braucht keine Hardware</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="53"/>
        <source>or type a driver URI, e.g. sim:/path/scene.json</source>
        <translation>oder eine Treiber-URI eingeben, z. B. sim:/pfad/szene.json</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="55"/>
        <source>cell:NAME_OR_FILE, sim:NAME_OR_FILE, playback:DIR. Overrides the list when not empty</source>
        <translation>cell:NAME_OR_FILE, sim:NAME_OR_FILE, playback:DIR. Hat Vorrang vor der Liste, wenn nicht leer</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="58"/>
        <source>Cell file…</source>
        <translation>Zellendatei…</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="59"/>
        <source>Pick a cell JSON file (resources/cells/README.md)</source>
        <translation>Eine Zellen-JSON-Datei wählen (resources/cells/README.md)</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="60"/>
        <source>Scene file…</source>
        <translation>Szenendatei…</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="61"/>
        <source>Pick a scene JSON file for the simulated cell</source>
        <translation>Eine Szenen-JSON-Datei für die simulierte Zelle wählen</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="62"/>
        <source>Recording…</source>
        <translation>Aufzeichnung…</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="65"/>
        <source>Pick a recording&apos;s folder (made with Record or --record) to play it back</source>
        <translation>Den Ordner einer Aufzeichnung wählen (mit Aufzeichnen oder --record erstellt), um sie wiederzugeben</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="78"/>
        <source>Connect</source>
        <translation>Verbinden</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="81"/>
        <source>Will connect to: %1</source>
        <translation>Verbindet mit: %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="89"/>
        <source>Cell file</source>
        <translation>Zellendatei</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="89"/>
        <source>Cells (*.json)</source>
        <translation>Zellen (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="110"/>
        <source>Scene file</source>
        <translation>Szenendatei</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="110"/>
        <source>Scenes (*.json)</source>
        <translation>Szenen (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="120"/>
        <source>Recording folder</source>
        <translation>Ordner der Aufzeichnung</translation>
    </message>
</context>
<context>
    <name>vgr::ui::GainTable</name>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Kp</source>
        <translation>Kp</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Ki</source>
        <translation>Ki</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Kd</source>
        <translation>Kd</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>D filter (s)</source>
        <translation>D-Filter (s)</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Output limit</source>
        <translation>Stellgrenze</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Rate limit</source>
        <translation>Ratengrenze</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="39"/>
        <source>Proportional gain: command per unit of error</source>
        <translation>Proportionalbeiwert: Stellwert je Einheit Regelabweichung</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="40"/>
        <source>Integral gain: removes steady-state error</source>
        <translation>Integralbeiwert: beseitigt die bleibende Regelabweichung</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="41"/>
        <source>Derivative gain: damps transients</source>
        <translation>Differentialbeiwert: dämpft Einschwingvorgänge</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="42"/>
        <source>Time constant of the low-pass filter on the measured derivative, seconds</source>
        <translation>Zeitkonstante des Tiefpassfilters auf der gemessenen Ableitung, Sekunden</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="43"/>
        <source>Largest command: mm/s for x, y, z; deg/s for roll, pitch, yaw; 0 = none</source>
        <translation>Größter Stellwert: mm/s für x, y, z; Grad/s für roll, pitch, yaw; 0 = keine</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="44"/>
        <source>Largest change of the command per second: mm/s² or deg/s²; 0 = none</source>
        <translation>Größte Änderung des Stellwerts pro Sekunde: mm/s² oder Grad/s²; 0 = keine</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="50"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="50"/>
        <source>deg</source>
        <translation>Grad</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="57"/>
        <source>Gains of the six loops. Double-click a cell to edit; the change applies to the running loops at once</source>
        <translation>Reglerparameter der sechs Regelkreise. Zum Bearbeiten doppelklicken; die Änderung gilt sofort für die laufenden Regelkreise</translation>
    </message>
</context>
<context>
    <name>vgr::ui::HandEyeCalibrationDialog</name>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="42"/>
        <source>Hand-eye calibration</source>
        <translation>Hand-Auge-Kalibrierung</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="65"/>
        <source>Stereo calibration…</source>
        <translation>Stereokalibrierung…</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="66"/>
        <source>Measure the board with the left camera of this calibration</source>
        <translation>Das Board mit der linken Kamera dieser Kalibrierung vermessen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="75"/>
        <source>Poses</source>
        <translation>Posen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="78"/>
        <source>Propose poses</source>
        <translation>Posen vorschlagen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="80"/>
        <source>Tilts about the board the camera sees now, checked against the workspace and speed limits</source>
        <translation>Neigungen um das Board, das die Kamera jetzt sieht, geprüft gegen Arbeitsraum- und Geschwindigkeitsgrenzen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="82"/>
        <source>Run poses</source>
        <translation>Posen anfahren</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="83"/>
        <source>Visit the poses and take a sample at each (STOP, Esc or Space stops)</source>
        <translation>Die Posen anfahren und an jeder eine Probe nehmen (STOPP, Esc oder Leertaste hält an)</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="84"/>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="94"/>
        <source>Jog by</source>
        <translation>Verfahren um</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="98"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="102"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="110"/>
        <source>Move the tool along or about its own axis</source>
        <translation>Das Werkzeug entlang oder um seine eigene Achse verfahren</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="115"/>
        <source>Take sample</source>
        <translation>Probe nehmen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="116"/>
        <source>Take the board as seen now, at the robot&apos;s pose (it must stand still)</source>
        <translation>Das Board so aufnehmen, wie es jetzt zu sehen ist, in der Pose des Roboters (er muss stillstehen)</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="129"/>
        <source>Solve</source>
        <translation>Lösen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="131"/>
        <source>Save mount…</source>
        <translation>Montage speichern…</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="132"/>
        <source>Write the chosen mount as the YAML --camera-mount reads</source>
        <translation>Die gewählte Montage als YAML schreiben, die --camera-mount liest</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="133"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="154"/>
        <source>STOP sent</source>
        <translation>STOPP gesendet</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="180"/>
        <source>Bring the board into view, then Propose poses</source>
        <translation>Das Board ins Bild bringen, dann Posen vorschlagen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="195"/>
        <source>Camera: the left camera of the stereo calibration (RMS %1 px)</source>
        <translation>Kamera: die linke Kamera der Stereokalibrierung (RMS %1 px)</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="197"/>
        <source>Camera: calibrated from the samples when solving (or load a stereo calibration)</source>
        <translation>Kamera: beim Lösen aus den Proben kalibriert (oder eine Stereokalibrierung laden)</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="209"/>
        <source>Stereo calibration</source>
        <translation>Stereokalibrierung</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="210"/>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="510"/>
        <source>Calibration (*.yaml *.yml)</source>
        <translation>Kalibrierung (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="244"/>
        <source>Pose %1 of %2: %3</source>
        <translation>Pose %1 von %2: %3</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="249"/>
        <source>Poses done, samples: %n; Solve</source>
        <translation>
            <numerusform>Posen fertig, %n Probe; Lösen</numerusform>
            <numerusform>Posen fertig, %n Proben; Lösen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="252"/>
        <source>Poses stopped at pose %1: %2</source>
        <translation>Posen bei Pose %1 angehalten: %2</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="272"/>
        <source>Solve with all five methods</source>
        <translation>Mit allen fünf Verfahren lösen</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="273"/>
        <source>Needs at least 5 samples</source>
        <translation>Braucht mindestens 5 Proben</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="309"/>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="319"/>
        <source>Cannot propose poses: %1</source>
        <translation>Keine Posen möglich: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="324"/>
        <source>Poses proposed: %n, about the board %1 mm away; Run poses</source>
        <translation>
            <numerusform>%n Pose vorgeschlagen, um das Board in %1 mm Abstand; Posen anfahren</numerusform>
            <numerusform>%n Posen vorgeschlagen, um das Board in %1 mm Abstand; Posen anfahren</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="338"/>
        <source>No sample here: %1</source>
        <translation>Hier keine Probe: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="342"/>
        <source>Samples: %n</source>
        <translation>
            <numerusform>%n Probe</numerusform>
            <numerusform>%n Proben</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="363"/>
        <source>Moving to the first pose</source>
        <translation>Fährt zur ersten Pose</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="400"/>
        <source>The robot is moving: take the sample when it stands still</source>
        <translation>Der Roboter fährt: die Probe nehmen, wenn er stillsteht</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="421"/>
        <source>Stereo calibration from the samples: %1</source>
        <translation>Stereokalibrierung aus den Proben: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="443"/>
        <source>Solving (samples: %n)…</source>
        <translation>
            <numerusform>Löse mit %n Probe…</numerusform>
            <numerusform>Löse mit %n Proben…</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="451"/>
        <source>Cannot solve: %1</source>
        <translation>Lösen nicht möglich: %1</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="456"/>
        <source> (calibrated from these samples)</source>
        <translation> (aus diesen Proben kalibriert)</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="463"/>
        <source>Solved (samples: %n)</source>
        <translation>
            <numerusform>Gelöst mit %n Probe</numerusform>
            <numerusform>Gelöst mit %n Proben</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="469"/>
        <source>Not solved yet</source>
        <translation>Noch nicht gelöst</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="475"/>
        <source>Chosen: %1. Camera in flange: %2, %3, %4 mm; roll %5°, pitch %6°, yaw %7°</source>
        <translation>Gewählt: %1. Kamera im Flansch: %2, %3, %4 mm; roll %5°, pitch %6°, yaw %7°</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="492"/>
        <source>%1: refused, %2</source>
        <translation>%1: abgelehnt, %2</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="501"/>
        <source>Nothing solved yet</source>
        <translation>Noch nichts gelöst</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="503"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="508"/>
        <source>Save the camera mount</source>
        <translation>Kameramontage speichern</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="520"/>
        <source>Live: no board in view (%1)</source>
        <translation>Live: kein Board im Bild (%1)</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="524"/>
        <source>Live: board found, %1 corners; its axes: x red, y green, z blue</source>
        <translation>Live: Board erkannt, %1 Ecken; Achsen: x rot, y grün, z blau</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="526"/>
        <source>Live: board found, %1 corners</source>
        <translation>Live: Board erkannt, %1 Ecken</translation>
    </message>
</context>
<context>
    <name>vgr::ui::HandEyeSolutionTable</name>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>Method</source>
        <translation>Verfahren</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>AX−XB mm</source>
        <translation>AX−XB mm</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>AX−XB deg</source>
        <translation>AX−XB Grad</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>At board mm</source>
        <translation>Am Board mm</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>Reprojection px</source>
        <translation>Rückprojektion px</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="31"/>
        <source>The best (smallest mismatch at the board) is preselected; select another row to save that method&apos;s mount</source>
        <translation>Das beste Verfahren (kleinste Abweichung am Board) ist vorgewählt; eine andere Zeile wählen, um die Montage dieses Verfahrens zu speichern</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="55"/>
        <source>failed: %1</source>
        <translation>fehlgeschlagen: %1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::ImageView</name>
    <message>
        <location filename="../ui/ImageView.cpp" line="34"/>
        <source>Left image. Click to pick. Wheel: zoom about the cursor; right or middle drag: pan; right double-click: fit the whole image.</source>
        <translation>Linkes Bild. Klicken zum Auswählen. Mausrad: um den Mauszeiger zoomen; rechte oder mittlere Maustaste ziehen: verschieben; rechter Doppelklick: ganzes Bild einpassen.</translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="125"/>
        <source>No image from the camera yet</source>
        <translation>Noch kein Bild von der Kamera</translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="154"/>
        <source>%1 %</source>
        <translation>%1 %</translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="228"/>
        <source>#%1  %2</source>
        <translation>#%1  %2</translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="246"/>
        <source>End</source>
        <translation>Ende</translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="251"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
</context>
<context>
    <name>vgr::ui::LanguageMenu</name>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="21"/>
        <source>&amp;Language</source>
        <translation>&amp;Sprache</translation>
    </message>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="25"/>
        <source>&amp;System default</source>
        <translation>&amp;Systemstandard</translation>
    </message>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="58"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
</context>
<context>
    <name>vgr::ui::LiveBoardView</name>
    <message>
        <location filename="../ui/LiveBoardView.cpp" line="10"/>
        <source>waiting for the camera…</source>
        <translation>warte auf die Kamera…</translation>
    </message>
    <message>
        <location filename="../ui/LiveBoardView.cpp" line="53"/>
        <source>Board found: %1 corners</source>
        <translation>Board erkannt: %1 Ecken</translation>
    </message>
    <message>
        <location filename="../ui/LiveBoardView.cpp" line="54"/>
        <source>No board: %1</source>
        <translation>Kein Board: %1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::LoopStatusBar</name>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="16"/>
        <source>disconnected</source>
        <translation>getrennt</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="18"/>
        <source>idle</source>
        <translation>bereit</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="20"/>
        <source>moving</source>
        <translation>fährt</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="22"/>
        <source>fault</source>
        <translation>Störung</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="30"/>
        <source>Frames per second delivered by the camera</source>
        <translation>Bilder pro Sekunde, die die Kamera liefert</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="30"/>
        <source>Camera 000.0 fps</source>
        <translation>Kamera 000.0 fps</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="32"/>
        <source>Time perception took for the newest frame</source>
        <translation>Zeit der Bildverarbeitung für das neueste Bild</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="32"/>
        <source>Perception 000.0 ms</source>
        <translation>Erkennung 000.0 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="33"/>
        <source>Control loop rate and its jitter (standard deviation of the period)</source>
        <translation>Takt des Regelkreises und sein Jitter (Standardabweichung der Periode)</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="34"/>
        <source>Control 0000.0 Hz ± 00.00 ms</source>
        <translation>Regelung 0000.0 Hz ± 00.00 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="35"/>
        <source>From image capture to the robot command computed from it</source>
        <translation>Von der Bildaufnahme bis zum daraus berechneten Roboterbefehl</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="36"/>
        <source>Latency 0000 ms</source>
        <translation>Latenz 0000 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="37"/>
        <source>Robot link health and robot mode</source>
        <translation>Zustand der Roboterverbindung und Robotermodus</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="37"/>
        <source>Robot: link DOWN, disconnected</source>
        <translation>Roboter: Verbindung AUS, getrennt</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="38"/>
        <source>The robot controller&apos;s link</source>
        <translation>Die Verbindung zur Robotersteuerung</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="39"/>
        <source>Robot: link OK, moving · EGM 192.168.125.1:6510 · 250 Hz ± 0.19 ms · last 2 ms</source>
        <translation>Roboter: Verbindung OK, fährt · EGM 192.168.125.1:6510 · 250 Hz ± 0.19 ms · zuletzt 2 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="43"/>
        <source>Commands limited by the safety limits, and ticks the watchdog held because the observation or robot state was stale</source>
        <translation>Durch die Sicherheitsgrenzen begrenzte Befehle und Takte, die der Watchdog gehalten hat, weil Beobachtung oder Roboterzustand veraltet waren</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="45"/>
        <source>Clamped 000000 · Holds 000000</source>
        <translation>Begrenzt 000000 · Gehalten 000000</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="59"/>
        <source>Camera %1 fps</source>
        <translation>Kamera %1 fps</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="61"/>
        <source>Perception %1 ms</source>
        <translation>Erkennung %1 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="62"/>
        <source>Control %1 Hz ± %2 ms</source>
        <translation>Regelung %1 Hz ± %2 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="66"/>
        <source>Latency %1 ms</source>
        <translation>Latenz %1 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="69"/>
        <source>Robot: link %1, %2</source>
        <translation>Roboter: Verbindung %1, %2</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="70"/>
        <source>OK</source>
        <translation>OK</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="70"/>
        <source>DOWN</source>
        <translation>AUS</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="83"/>
        <source> · %1 %2</source>
        <translation> · %1 %2</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="85"/>
        <source> · %1 Hz ± %2 ms</source>
        <translation> · %1 Hz ± %2 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="88"/>
        <source> · last %1 ms</source>
        <translation> · zuletzt %1 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="89"/>
        <source> · no message yet</source>
        <translation> · noch keine Nachricht</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="91"/>
        <source>motors %1 · %2 %3 · %4 %5</source>
        <translation>Antriebe %1 · %2 %3 · %4 %5</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="96"/>
        <source>The robot controller&apos;s link: address, motors, %1 and %2 states, messages per second with the jitter of their interval, and the age of the newest message.</source>
        <translation>Die Verbindung zur Robotersteuerung: Adresse, Antriebe, Zustände von %1 und %2, Nachrichten pro Sekunde mit dem Jitter ihres Abstands und das Alter der neuesten Nachricht.</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="101"/>
        <source>
Answer time (message received to answer sent): median %1 ms, 99th percentile %2 ms.</source>
        <translation>
Antwortzeit (Nachricht empfangen bis Antwort gesendet): Median %1 ms, 99. Perzentil %2 ms.</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="105"/>
        <source>
Datagrams ignored (malformed or from another address): %1.</source>
        <translation>
Ignorierte Datagramme (fehlerhaft oder von einer anderen Adresse): %1.</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="111"/>
        <source>Clamped %1 · Holds %2</source>
        <translation>Begrenzt %1 · Gehalten %2</translation>
    </message>
</context>
<context>
    <name>vgr::ui::MainWindow</name>
    <message>
        <location filename="../ui/MainWindow.cpp" line="53"/>
        <source>VGR Operator</source>
        <translation>VGR-Bedienung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="73"/>
        <location filename="../ui/MainWindow.cpp" line="107"/>
        <source>Point cloud</source>
        <translation>Punktwolke</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="74"/>
        <source>Tuning</source>
        <translation>Reglereinstellung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="75"/>
        <source>The measured cloud, the target and the contour path</source>
        <translation>Die gemessene Wolke, das Zielobjekt und der Konturpfad</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="76"/>
        <source>Gains, relay auto-tune and step tests (Ctrl+T)</source>
        <translation>Reglerparameter, Relais-Auto-Tuning und Sprungtests (Strg+T)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="78"/>
        <source>Stereo</source>
        <translation>Stereo</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="80"/>
        <source>The stereo matcher: disparity, right image, timing and parameters (Ctrl+D)</source>
        <translation>Der Stereo-Matcher: Disparität, rechtes Bild, Zeiten und Parameter (Strg+D)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="110"/>
        <source>Tuning panel</source>
        <translation>Reglereinstellung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="114"/>
        <source>Stereo matcher</source>
        <translation>Stereo-Matcher</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="139"/>
        <location filename="../ui/MainWindow.cpp" line="143"/>
        <source>Click the contour start point</source>
        <translation>Den Startpunkt der Kontur anklicken</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="144"/>
        <source>Click to move the nearer point, or press Start</source>
        <translation>Klicken, um den näheren Punkt zu verschieben, oder Start drücken</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="146"/>
        <location filename="../ui/MainWindow.cpp" line="186"/>
        <source>Click the target to track</source>
        <translation>Das zu verfolgende Zielobjekt anklicken</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="149"/>
        <source>Set up the step test in the tuning panel, then press Start</source>
        <translation>Den Sprungtest in der Reglereinstellung einrichten, dann Start drücken</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="156"/>
        <source>Drag on the image to move the plate; untoggle to pick again</source>
        <translation>Im Bild ziehen, um die Platte zu verschieben; zum Auswählen wieder ausschalten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="192"/>
        <source>Overlays</source>
        <translation>Einblendungen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="204"/>
        <source>Band-pass mask</source>
        <translation>Bandpass-Maske</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="205"/>
        <source>Show the pixels inside the height band around the target</source>
        <translation>Die Pixel im Höhenband um das Zielobjekt zeigen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="207"/>
        <source>Candidates</source>
        <translation>Kandidaten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="208"/>
        <source>Show every candidate blob with its id, score and why the chosen one won</source>
        <translation>Jeden Kandidaten-Blob mit Nummer und Bewertung zeigen und warum der gewählte gewonnen hat</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="211"/>
        <source>Prediction</source>
        <translation>Vorhersage</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="212"/>
        <source>Show where the target is predicted while it is not seen</source>
        <translation>Zeigen, wo das Zielobjekt vorhergesagt wird, solange es nicht zu sehen ist</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="214"/>
        <source>Axes</source>
        <translation>Achsen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="214"/>
        <source>Show the measured major (orange) and minor (blue) axes</source>
        <translation>Die gemessene Haupt- (orange) und Nebenachse (blau) zeigen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="235"/>
        <source>Fit image</source>
        <translation>Bild einpassen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="237"/>
        <source>Show the whole image again (Ctrl+0)</source>
        <translation>Wieder das ganze Bild zeigen (Strg+0)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="239"/>
        <source>Reset cloud view</source>
        <translation>Wolkenansicht zurücksetzen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="242"/>
        <source>Frame the current cloud again, seen from behind the camera (Ctrl+R)</source>
        <translation>Die aktuelle Wolke wieder einpassen, von hinter der Kamera gesehen (Strg+R)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="245"/>
        <source>Recording</source>
        <translation>Aufzeichnung</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="252"/>
        <source>&amp;Cell</source>
        <translation>&amp;Zelle</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="258"/>
        <source>&amp;Connect to…</source>
        <translation>&amp;Verbinden mit…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="260"/>
        <source>Choose the camera and robot drivers (simulated cell or real)</source>
        <translation>Kamera- und Robotertreiber wählen (simulierte Zelle oder echte)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="262"/>
        <source>&amp;Record…</source>
        <translation>&amp;Aufzeichnen…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="265"/>
        <source>Record the live camera into a new folder under the one you choose</source>
        <translation>Die Live-Kamera in einen neuen Ordner unter dem gewählten aufzeichnen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="268"/>
        <source>Calibrate &amp;stereo…</source>
        <translation>Ste&amp;reo kalibrieren…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="270"/>
        <source>Guided stereo calibration over the live camera</source>
        <translation>Geführte Stereokalibrierung mit der Live-Kamera</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="272"/>
        <source>Calibrate &amp;hand-eye…</source>
        <translation>&amp;Hand-Auge kalibrieren…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="274"/>
        <source>Camera-to-flange calibration: the robot visits poses about the board</source>
        <translation>Kalibrierung Kamera zu Flansch: der Roboter fährt Posen um das Board an</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="277"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="280"/>
        <source>&amp;View</source>
        <translation>&amp;Ansicht</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="281"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="282"/>
        <source>&amp;Keys and mouse</source>
        <translation>&amp;Tasten und Maus</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="285"/>
        <source>Keys and mouse</source>
        <translation>Tasten und Maus</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="286"/>
        <source>Esc or Space: STOP (anywhere, always)
Image: left click picks; wheel zooms; right or middle drag pans; right double-click or Ctrl+0 fits
Cloud: left drag rotates; right drag or wheel zooms; middle or Shift+left drag pans; Ctrl+R or Reset view frames the current cloud again
Ctrl+1..4: band-pass mask, candidates, prediction, axes
Ctrl+L: point cloud; Ctrl+T: tuning panel; Ctrl+K: connect to another cell
Ctrl+O: open a cell file; Ctrl+S: save the cell with the gains in use</source>
        <translation>Esc oder Leertaste: STOPP (überall, immer)
Bild: Linksklick wählt aus; Mausrad zoomt; rechte oder mittlere Maustaste ziehen verschiebt; rechter Doppelklick oder Strg+0 passt ein
Wolke: linke Maustaste ziehen dreht; rechte Maustaste ziehen oder Mausrad zoomt; mittlere oder Umschalt+linke Maustaste ziehen verschiebt; Strg+R oder Ansicht zurücksetzen passt die aktuelle Wolke wieder ein
Strg+1..4: Bandpass-Maske, Kandidaten, Vorhersage, Achsen
Strg+L: Punktwolke; Strg+T: Reglereinstellung; Strg+K: mit einer anderen Zelle verbinden
Strg+O: Zellendatei öffnen; Strg+S: die Zelle mit den aktuellen Reglerparametern speichern</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="355"/>
        <source>not connected</source>
        <translation>nicht verbunden</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="402"/>
        <source>robot held %1 % of the time</source>
        <translation>Roboter %1 % der Zeit gehalten</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="464"/>
        <source>Step mode: clicks do nothing; use Track or Contour to pick</source>
        <translation>Sprungmodus: Klicks bewirken nichts; zum Auswählen Verfolgen oder Kontur nehmen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="521"/>
        <source>Start set; click the end point</source>
        <translation>Start gesetzt; den Endpunkt anklicken</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="527"/>
        <source>Path set; press Start to run it, or click to move the nearer point</source>
        <translation>Pfad gesetzt; Start drücken, um ihn abzufahren, oder klicken, um den näheren Punkt zu verschieben</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="533"/>
        <source>Start point moved</source>
        <translation>Startpunkt verschoben</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="533"/>
        <source>End point moved</source>
        <translation>Endpunkt verschoben</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="544"/>
        <source>Click the target in the image first</source>
        <translation>Zuerst das Zielobjekt im Bild anklicken</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="551"/>
        <source>Pick the start and the end point first</source>
        <translation>Zuerst Start- und Endpunkt wählen</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="566"/>
        <source>STOP sent</source>
        <translation>STOPP gesendet</translation>
    </message>
</context>
<context>
    <name>vgr::ui::ModeBar</name>
    <message>
        <location filename="../ui/ModeBar.cpp" line="15"/>
        <source>Idle</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="17"/>
        <source>Tracking</source>
        <translation>Verfolgung</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="19"/>
        <source>Target lost</source>
        <translation>Ziel verloren</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="21"/>
        <source>Contour: approaching start</source>
        <translation>Kontur: Anfahrt zum Start</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="23"/>
        <source>Contour running</source>
        <translation>Kontur läuft</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="25"/>
        <location filename="../ui/ModeBar.cpp" line="93"/>
        <source>Step test</source>
        <translation>Sprungtest</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="27"/>
        <source>Auto-tune</source>
        <translation>Auto-Tuning</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="29"/>
        <source>Calibrating</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="31"/>
        <source>FAULT</source>
        <translation>STÖRUNG</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="33"/>
        <source>Unknown</source>
        <translation>Unbekannt</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="64"/>
        <source>robot state</source>
        <translation>Roboterzustand</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="64"/>
        <source>camera data</source>
        <translation>Kameradaten</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="67"/>
        <source>no %1</source>
        <translation>keine %1</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="68"/>
        <source>%1 %2 ms old</source>
        <translation>%1 %2 ms alt</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="69"/>
        <source>Robot held %1 % of the time: %2 (limit %3 ms)</source>
        <translation>Roboter %1 % der Zeit gehalten: %2 (Grenze %3 ms)</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="87"/>
        <source>Track</source>
        <translation>Verfolgen</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="88"/>
        <source>A click on the image selects the target (height sampled in a 5×5 window) and the robot follows it</source>
        <translation>Ein Klick ins Bild wählt das Zielobjekt (Höhe aus einem 5×5-Fenster) und der Roboter folgt ihm</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="90"/>
        <source>Contour</source>
        <translation>Kontur</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="91"/>
        <source>The first click sets the start point, the second the end point; later clicks move the nearer point. Start runs the path</source>
        <translation>Der erste Klick setzt den Startpunkt, der zweite den Endpunkt; weitere Klicks verschieben den näheren Punkt. Start fährt den Pfad ab</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="94"/>
        <source>Start runs the step test set up in the tuning panel; the other axes are held</source>
        <translation>Start fährt den in der Reglereinstellung eingerichteten Sprungtest; die anderen Achsen werden gehalten</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="110"/>
        <source>Start on click</source>
        <translation>Start bei Klick</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="112"/>
        <source>Checked: tracking starts as soon as the target is clicked (as in the paper). Unchecked: a click only selects; Start begins tracking</source>
        <translation>Ein: die Verfolgung beginnt, sobald das Zielobjekt angeklickt ist (wie im Paper). Aus: ein Klick wählt nur aus; Start beginnt die Verfolgung</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="120"/>
        <source>Clear points</source>
        <translation>Punkte löschen</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="121"/>
        <source>Forget the contour start and end points and pick them again</source>
        <translation>Start- und Endpunkt der Kontur verwerfen und neu wählen</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="127"/>
        <source>Move plate</source>
        <translation>Platte verschieben</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="131"/>
        <source>Simulated cell: drag on the image to move the hand-held target, as the operator moved the Perspex plate in the paper</source>
        <translation>Simulierte Zelle: im Bild ziehen, um das handgeführte Zielobjekt zu bewegen, wie der Bediener im Paper die Plexiglasplatte bewegte</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="136"/>
        <source>Start</source>
        <translation>Start</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="156"/>
        <source>STOP</source>
        <translation>STOPP</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="159"/>
        <source>Stop the robot now (Esc or Space). Always available</source>
        <translation>Den Roboter sofort anhalten (Esc oder Leertaste). Immer verfügbar</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="184"/>
        <source>Start tracking the selected target</source>
        <translation>Die Verfolgung des gewählten Zielobjekts starten</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="187"/>
        <source>Run the contour from the start point to the end point</source>
        <translation>Die Kontur vom Startpunkt zum Endpunkt abfahren</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="190"/>
        <source>Run the step test set up in the tuning panel</source>
        <translation>Den in der Reglereinstellung eingerichteten Sprungtest fahren</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="202"/>
        <source>select a target</source>
        <translation>Zielobjekt wählen</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="203"/>
        <source>recording</source>
        <translation>zeichnet auf</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="204"/>
        <source>relay running</source>
        <translation>Relaisversuch läuft</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="205"/>
        <source>contour: settling over the end point</source>
        <translation>Kontur: Einschwingen über dem Endpunkt</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="206"/>
        <source>contour finished: reached the end point</source>
        <translation>Kontur fertig: Endpunkt erreicht</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="207"/>
        <source>step test finished</source>
        <translation>Sprungtest fertig</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="208"/>
        <source>calibration moves done: back at the start pose</source>
        <translation>Kalibrierfahrten fertig: zurück in der Startpose</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="240"/>
        <source>What the cell is doing now, and why when it is not:
%1</source>
        <translation>Was die Zelle gerade tut, und warum, wenn nicht:
%1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::PlaybackBar</name>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="28"/>
        <source>One frame back (pauses)</source>
        <translation>Ein Bild zurück (hält an)</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="29"/>
        <location filename="../ui/PlaybackBar.cpp" line="104"/>
        <source>Pause</source>
        <translation>Pause</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="31"/>
        <source>One frame forward (pauses)</source>
        <translation>Ein Bild vor (hält an)</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="33"/>
        <source>Playback speed, times the recorded frame rate</source>
        <translation>Wiedergabegeschwindigkeit, Vielfaches der aufgezeichneten Bildrate</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="35"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="36"/>
        <source>As fast as possible</source>
        <translation>So schnell wie möglich</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="39"/>
        <source>Position in the recording: drag, click or use the arrow keys</source>
        <translation>Position in der Aufzeichnung: ziehen, klicken oder die Pfeiltasten benutzen</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="43"/>
        <location filename="../ui/PlaybackBar.cpp" line="111"/>
        <source>Frame %1 of %2 · %3</source>
        <translation>Bild %1 von %2 · %3</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="104"/>
        <source>Play</source>
        <translation>Wiedergabe</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="118"/>
        <source>Damaged frame skipped: %1</source>
        <translation>Beschädigtes Bild übersprungen: %1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::RecordControls</name>
    <message>
        <location filename="../ui/RecordControls.cpp" line="33"/>
        <source>Record</source>
        <translation>Aufzeichnen</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="38"/>
        <source>Record the live camera into a new folder, in the layout --record writes and playback reads (Cell → Record… chooses where)</source>
        <translation>Die Live-Kamera in einen neuen Ordner aufzeichnen, im Format, das --record schreibt und die Wiedergabe liest (Zelle → Aufzeichnen… wählt den Ort)</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="47"/>
        <source>REC 00:00 · frames: 00000 · 000.0 MiB</source>
        <translation>REC 00:00 · Bilder: 00000 · 000.0 MiB</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="76"/>
        <source>Not recording</source>
        <translation>Keine Aufzeichnung</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="78"/>
        <source>Recording not started: %1</source>
        <translation>Aufzeichnung nicht gestartet: %1</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="85"/>
        <source>Recording into %1</source>
        <translation>Zeichne auf in %1</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="93"/>
        <source>Record into a new folder under</source>
        <translation>In einen neuen Ordner aufzeichnen unter</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/RecordControls.cpp" line="123"/>
        <source>%1 · frames: %n · %2</source>
        <comment>elapsed time, frames, size on disk</comment>
        <translation>
            <numerusform>%1 · Bilder: %n · %2</numerusform>
            <numerusform>%1 · Bilder: %n · %2</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="126"/>
        <source>REC %1</source>
        <translation>REC %1</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="132"/>
        <source>Recorded %1</source>
        <translation>%1 aufgezeichnet</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="135"/>
        <source>Stopped: %1</source>
        <translation>Angehalten: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/RecordControls.cpp" line="142"/>
        <source>Recording finished in %1 (frames: %n)</source>
        <translation>
            <numerusform>Aufzeichnung in %1 beendet (%n Bild)</numerusform>
            <numerusform>Aufzeichnung in %1 beendet (%n Bilder)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/RecordControls.cpp" line="144"/>
        <source>Recording stopped: %1 (frames kept: %n)</source>
        <translation>
            <numerusform>Aufzeichnung angehalten: %1 (%n Bild behalten)</numerusform>
            <numerusform>Aufzeichnung angehalten: %1 (%n Bilder behalten)</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>vgr::ui::SampleThumbnails</name>
    <message>
        <location filename="../ui/SampleThumbnails.cpp" line="16"/>
        <source>The kept samples; select one and press Delete to remove it</source>
        <translation>Die behaltenen Proben; eine wählen und Entf drücken, um sie zu entfernen</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StepChart</name>
    <message>
        <location filename="../ui/StepChart.cpp" line="35"/>
        <source>time since step (s)</source>
        <translation>Zeit seit dem Sprung (s)</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="38"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="46"/>
        <source>Set point (dashed) and measured response of step tests. Earlier runs stay until Clear</source>
        <translation>Sollwert (gestrichelt) und gemessene Antwort der Sprungtests. Frühere Läufe bleiben bis Löschen</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="73"/>
        <source>#%1 %2 set point</source>
        <translation>#%1 %2 Sollwert</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="75"/>
        <source>#%1 %2 response</source>
        <translation>#%1 %2 Antwort</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="87"/>
        <source>predicted (auto-tune)</source>
        <translation>vorhergesagt (Auto-Tuning)</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StepTestPanel</name>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="50"/>
        <source>The axis that gets the step; the other five are held</source>
        <translation>Die Achse, die den Sprung bekommt; die anderen fünf werden gehalten</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="54"/>
        <source>Size of the step: mm for x, y, z; degrees for roll, pitch, yaw</source>
        <translation>Sprunghöhe: mm für x, y, z; Grad für roll, pitch, yaw</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="58"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="60"/>
        <source>How long the response is recorded after the step</source>
        <translation>Wie lange die Antwort nach dem Sprung aufgezeichnet wird</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="61"/>
        <source>Run step</source>
        <translation>Sprung starten</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="62"/>
        <source>Run the step test on the connected robot</source>
        <translation>Den Sprungtest am verbundenen Roboter fahren</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="63"/>
        <source>Clear</source>
        <translation>Löschen</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="64"/>
        <source>Remove all runs from the chart and the table</source>
        <translation>Alle Läufe aus Diagramm und Tabelle entfernen</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="65"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="66"/>
        <source>Save the selected run (or the last one) as CSV</source>
        <translation>Den gewählten Lauf (oder den letzten) als CSV speichern</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="67"/>
        <source>PNG…</source>
        <translation>PNG…</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="68"/>
        <source>Save the chart as a PNG image</source>
        <translation>Das Diagramm als PNG-Bild speichern</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="69"/>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Axis</source>
        <translation>Achse</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="71"/>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Step</source>
        <translation>Sprung</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="73"/>
        <source>for</source>
        <translation>für</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Run</source>
        <translation>Lauf</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Rise (s)</source>
        <translation>Anstieg (s)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="88"/>
        <source>Overshoot (%)</source>
        <translation>Überschw. (%)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="88"/>
        <source>Settling (s)</source>
        <translation>Einschw. (s)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="88"/>
        <source>SS error</source>
        <translation>Bleib. Abw.</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="89"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="100"/>
        <source>Metrics of completed runs: rise time 10–90 %, overshoot beyond the set point, settling into a 2 % band, steady-state error over the last 10 % of the record, integral of absolute error</source>
        <translation>Kennwerte der abgeschlossenen Läufe: Anstiegszeit 10–90 %, Überschwingen über den Sollwert, Einschwingen in ein 2-%-Band, bleibende Regelabweichung über die letzten 10 % der Aufzeichnung, Integral des Betrags der Regelabweichung</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="127"/>
        <source> mm</source>
        <translation> mm</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="127"/>
        <source> °</source>
        <translation> °</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="135"/>
        <source>A step of 0 measures nothing: set an amplitude</source>
        <translation>Ein Sprung von 0 misst nichts: eine Sprunghöhe einstellen</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="166"/>
        <source>no rise</source>
        <translation>kein Anstieg</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="170"/>
        <source>Run %1 started %2 %3 from its set point: the robot was not at rest, so these figures include its approach. Track the target until it is centred, then run the step again.</source>
        <translation>Lauf %1 begann %2 %3 vom Sollwert entfernt: der Roboter war nicht in Ruhe, daher enthalten die Kennwerte seine Anfahrt. Das Zielobjekt verfolgen, bis es zentriert ist, dann den Sprung wiederholen.</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="180"/>
        <source>The response never passed 10 % and 90 % of the step</source>
        <translation>Die Antwort hat 10 % und 90 % des Sprungs nie überschritten</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="211"/>
        <location filename="../ui/StepTestPanel.cpp" line="220"/>
        <source>No step run to export yet</source>
        <translation>Noch kein Sprunglauf zum Exportieren</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="226"/>
        <source>Export step run</source>
        <translation>Sprunglauf exportieren</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="227"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV-Dateien (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="231"/>
        <location filename="../ui/StepTestPanel.cpp" line="241"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="236"/>
        <source>Save chart</source>
        <translation>Diagramm speichern</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="237"/>
        <source>PNG images (*.png)</source>
        <translation>PNG-Bilder (*.png)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="241"/>
        <source>Could not write %1</source>
        <translation>%1 konnte nicht geschrieben werden</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StereoCalibrationDialog</name>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="43"/>
        <source>Stereo calibration</source>
        <translation>Stereokalibrierung</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="59"/>
        <source>Coverage</source>
        <translation>Abdeckung</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="77"/>
        <source>Remove sample</source>
        <translation>Probe entfernen</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="78"/>
        <source>Remove the selected sample (Delete)</source>
        <translation>Die gewählte Probe entfernen (Entf)</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="79"/>
        <source>Load samples…</source>
        <translation>Proben laden…</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="81"/>
        <source>Calibrate again from a folder of image pairs (left-NNNN.png, right-NNNN.png), e.g. one saved here</source>
        <translation>Erneut aus einem Ordner mit Bildpaaren kalibrieren (left-NNNN.png, right-NNNN.png), z. B. einem hier gespeicherten</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="83"/>
        <source>Keep intrinsics of an earlier calibration</source>
        <translation>Intrinsische Parameter einer früheren Kalibrierung behalten</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="85"/>
        <source>Keep K1, D1, K2, D2 of a calibration file; solve the right camera&apos;s pose (R, T) only</source>
        <translation>K1, D1, K2, D2 einer Kalibrierdatei behalten; nur die Pose der rechten Kamera (R, T) bestimmen</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="87"/>
        <source>Calibrate</source>
        <translation>Kalibrieren</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="89"/>
        <source>Save…</source>
        <translation>Speichern…</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="90"/>
        <source>Write stereo.yaml and the samples&apos; images into a folder</source>
        <translation>stereo.yaml und die Bilder der Proben in einen Ordner schreiben</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="91"/>
        <source>Close</source>
        <translation>Schließen</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="137"/>
        <source>Hold the board in view of both cameras, then move it: across the image, near and far, tilted</source>
        <translation>Das Board in den Blick beider Kameras halten, dann bewegen: quer durchs Bild, nah und fern, geneigt</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="172"/>
        <source>This camera delivers no right image: a stereo calibration needs both</source>
        <translation>Diese Kamera liefert kein rechtes Bild: eine Stereokalibrierung braucht beide</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="192"/>
        <source>Board seen in the left image only</source>
        <translation>Board nur im linken Bild gesehen</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="193"/>
        <source>Board seen in the right image only</source>
        <translation>Board nur im rechten Bild gesehen</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="194"/>
        <source>No board in view</source>
        <translation>Kein Board im Bild</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="201"/>
        <source>sample %1</source>
        <translation>Probe %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="202"/>
        <source>Sample kept (in all: %n)</source>
        <translation>
            <numerusform>Probe behalten (insgesamt %n)</numerusform>
            <numerusform>Probe behalten (insgesamt %n)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="207"/>
        <source>Board seen, but too like a kept sample: move or tilt it</source>
        <translation>Board gesehen, aber zu ähnlich einer behaltenen Probe: verschieben oder neigen</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="219"/>
        <source>Sample removed (left: %n)</source>
        <translation>
            <numerusform>Probe entfernt (%n übrig)</numerusform>
            <numerusform>Probe entfernt (%n übrig)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="229"/>
        <source>Calibrate from the samples (%n)</source>
        <translation>
            <numerusform>Aus der Probe kalibrieren (%n)</numerusform>
            <numerusform>Aus den Proben kalibrieren (%n)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="230"/>
        <source>Available when every bar is full, or from %n samples</source>
        <translation>
            <numerusform>Verfügbar, wenn jeder Balken voll ist, oder ab %n Probe</numerusform>
            <numerusform>Verfügbar, wenn jeder Balken voll ist, oder ab %n Proben</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="259"/>
        <source>Calibrating (samples: %n)…</source>
        <translation>
            <numerusform>Kalibriere mit %n Probe…</numerusform>
            <numerusform>Kalibriere mit %n Proben…</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="268"/>
        <source>Calibration failed: %1</source>
        <translation>Kalibrierung fehlgeschlagen: %1</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="273"/>
        <source>Calibrated; hold the board in view to check it live</source>
        <translation>Kalibriert; das Board im Bild halten, um live zu prüfen</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="281"/>
        <source>Not calibrated yet</source>
        <translation>Noch nicht kalibriert</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="287"/>
        <source>RMS %1 px; epipolar RMS after rectification %2 px; left fx %3 fy %4 px, right fx %5 fy %6 px; baseline %7 mm; views used: %8</source>
        <translation>RMS %1 px; epipolarer RMS nach der Rektifizierung %2 px; links fx %3 fy %4 px, rechts fx %5 fy %6 px; Basis %7 mm; verwendete Ansichten: %8</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="297"/>
        <source> (intrinsics kept)</source>
        <translation> (intrinsische Parameter behalten)</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="299"/>
        <source>
rejected %1: %2</source>
        <translation>
abgelehnt %1: %2</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="307"/>
        <source>Live: the board is not in view of both cameras</source>
        <translation>Live: das Board ist nicht im Blick beider Kameras</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="310"/>
        <source>Live: epipolar error %1 px RMS, %2 px max</source>
        <translation>Live: epipolarer Fehler %1 px RMS, %2 px max.</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="314"/>
        <source>; square %1 mm (board: %2 mm)</source>
        <translation>; Feld %1 mm (Board: %2 mm)</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="326"/>
        <source>Keeping K1, D1, K2, D2 of %1</source>
        <translation>Behalte K1, D1, K2, D2 von %1</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="335"/>
        <source>Keep the intrinsics of</source>
        <translation>Die intrinsischen Parameter behalten von</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="336"/>
        <source>Calibration (*.yaml *.yml)</source>
        <translation>Kalibrierung (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="347"/>
        <source>Nothing calibrated yet</source>
        <translation>Noch nichts kalibriert</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="349"/>
        <source>%1: cannot create the folder</source>
        <translation>%1: Ordner kann nicht angelegt werden</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="353"/>
        <source>Saved %1 and the image pairs (%n)</source>
        <translation>
            <numerusform>%1 und %n Bildpaar gespeichert</numerusform>
            <numerusform>%1 und %n Bildpaare gespeichert</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="360"/>
        <source>Save the calibration into</source>
        <translation>Die Kalibrierung speichern in</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="376"/>
        <source>Loading the samples of %1…</source>
        <translation>Lade die Proben von %1…</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="384"/>
        <source>Cannot load: %1</source>
        <translation>Laden nicht möglich: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="395"/>
        <source>Loaded samples: %n</source>
        <translation>
            <numerusform>%n Probe geladen</numerusform>
            <numerusform>%n Proben geladen</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="405"/>
        <source>Load the samples of</source>
        <translation>Die Proben laden von</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StereoMatcherForm</name>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="15"/>
        <source>SGBM (5 directions)</source>
        <translation>SGBM (5 Richtungen)</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="16"/>
        <source>SGBM HH (8 directions, full)</source>
        <translation>SGBM HH (8 Richtungen, vollständig)</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="17"/>
        <source>SGBM 3-way (3 directions)</source>
        <translation>SGBM 3-Wege (3 Richtungen)</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="18"/>
        <source>Block matching (BM)</source>
        <translation>Blockvergleich (BM)</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="20"/>
        <source>Which OpenCV matcher runs. SGBM smooths the disparity along 5 directions; HH along 8, better on slanted surfaces but several times slower and with much more memory; 3-way along 3, the fastest SGBM, a little noisier. BM compares blocks only: the fastest, with holes wherever the texture is weak.</source>
        <translation>Welcher OpenCV-Matcher läuft. SGBM glättet die Disparität entlang 5 Richtungen; HH entlang 8, besser auf schrägen Flächen, aber mehrfach langsamer und mit viel mehr Speicher; 3-Wege entlang 3, das schnellste SGBM, etwas verrauschter. BM vergleicht nur Blöcke: am schnellsten, mit Löchern, wo die Textur schwach ist.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="24"/>
        <source>Algorithm</source>
        <translation>Algorithmus</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="27"/>
        <source>Disparities</source>
        <translation>Disparitäten</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="28"/>
        <source>How many disparities are searched from the minimum, a multiple of 16. More reaches nearer surfaces (the nearest depth is f·B / (min + this)), but the match takes proportionally longer and the leftmost columns of that width cannot be matched.</source>
        <translation>Wie viele Disparitäten ab dem Minimum gesucht werden, ein Vielfaches von 16. Mehr erreicht nähere Flächen (die nächste Tiefe ist f·B / (Minimum + dieser Wert)), aber der Vergleich dauert entsprechend länger, und die linken Spalten dieser Breite können nicht zugeordnet werden.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="32"/>
        <source>Minimum disparity</source>
        <translation>Minimale Disparität</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="33"/>
        <source>The smallest disparity searched, in pixels: the farthest depth seen is f·B / this. Raising it drops the far background and shifts the searched range nearer.</source>
        <translation>Die kleinste gesuchte Disparität in Pixeln: die fernste sichtbare Tiefe ist f·B / dieser Wert. Ein höherer Wert lässt den fernen Hintergrund weg und verschiebt den Suchbereich nach vorn.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="36"/>
        <source>Block size</source>
        <translation>Blockgröße</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="37"/>
        <source>The side of the matched block, odd (SGBM 3 to 7, BM 5 to 21). Larger blocks match weak texture and give fewer holes, but blur edges and thin objects and take longer.</source>
        <translation>Die Seitenlänge des verglichenen Blocks, ungerade (SGBM 3 bis 7, BM 5 bis 21). Größere Blöcke finden auch schwache Textur und lassen weniger Löcher, verwischen aber Kanten und dünne Objekte und dauern länger.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="40"/>
        <source>P1 (small steps)</source>
        <translation>P1 (kleine Sprünge)</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="41"/>
        <source>SGBM&apos;s penalty on a 1-pixel change of disparity between neighbours; 0 takes 8·blockSize². Larger values smooth slanted and curved surfaces more.</source>
        <translation>Die SGBM-Strafe für eine Disparitätsänderung um 1 Pixel zwischen Nachbarn; 0 nimmt 8·Blockgröße². Größere Werte glätten schräge und gekrümmte Flächen stärker.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="43"/>
        <source>P2 (large steps)</source>
        <translation>P2 (große Sprünge)</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="44"/>
        <source>SGBM&apos;s penalty on larger jumps between neighbours, above P1; 0 takes 32·blockSize². Larger values give flatter, smoother surfaces but round off real depth edges.</source>
        <translation>Die SGBM-Strafe für größere Sprünge zwischen Nachbarn, über P1; 0 nimmt 32·Blockgröße². Größere Werte ergeben flachere, glattere Flächen, runden aber echte Tiefenkanten ab.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="47"/>
        <source>Uniqueness %</source>
        <translation>Eindeutigkeit %</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="48"/>
        <source>By how many percent the best match must beat the second best (5 to 15). Higher rejects more ambiguous pixels: fewer wrong matches, more holes.</source>
        <translation>Um wie viel Prozent die beste Zuordnung die zweitbeste übertreffen muss (5 bis 15). Höher verwirft mehr mehrdeutige Pixel: weniger falsche Zuordnungen, mehr Löcher.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="50"/>
        <source>Texture threshold</source>
        <translation>Texturschwelle</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="51"/>
        <source>The least texture a block needs to be matched: the sum of the horizontal gradient over the block (about 70 for a 5 px block of plain surface with 1 grey level of noise, several hundred on printed texture). Higher leaves plain surfaces unmatched instead of guessed, and holes in faint texture.</source>
        <translation>Die geringste Textur, die ein Block zum Zuordnen braucht: die Summe des waagerechten Gradienten über den Block (etwa 70 für einen 5-px-Block einer glatten Fläche mit 1 Graustufe Rauschen, mehrere Hundert auf gedruckter Textur). Höher lässt glatte Flächen unzugeordnet statt geraten, und Löcher in schwacher Textur.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="55"/>
        <source>Speckle window</source>
        <translation>Speckle-Fenster</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="56"/>
        <source>The largest patch of disparity, in pixels, removed as a speckle when it differs from its surroundings; 0 keeps every speckle. Larger removes more isolated blobs, and small real objects with them.</source>
        <translation>Die größte Disparitätsfläche in Pixeln, die als Speckle entfernt wird, wenn sie sich von ihrer Umgebung unterscheidet; 0 behält jeden Speckle. Größer entfernt mehr vereinzelte Flecken, und kleine echte Objekte mit ihnen.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="59"/>
        <source>Speckle range</source>
        <translation>Speckle-Bereich</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="60"/>
        <source>How much the disparity may vary inside one connected patch, in pixels (1 or 2). Larger joins more into one patch, so fewer speckles are removed.</source>
        <translation>Wie stark die Disparität innerhalb einer zusammenhängenden Fläche schwanken darf, in Pixeln (1 oder 2). Größer fasst mehr zu einer Fläche zusammen, sodass weniger Speckles entfernt werden.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="62"/>
        <source>Left-right check</source>
        <translation>Links-rechts-Prüfung</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="63"/>
        <source>The largest difference, in pixels, between the left-to-right and the right-to-left match; -1 turns the check off. Smaller rejects more occluded and wrong pixels, leaving more holes.</source>
        <translation>Die größte Differenz in Pixeln zwischen der Zuordnung von links nach rechts und von rechts nach links; -1 schaltet die Prüfung ab. Kleiner verwirft mehr verdeckte und falsche Pixel und lässt mehr Löcher.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="66"/>
        <source>Prefilter cap</source>
        <translation>Vorfilter-Grenze</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="67"/>
        <source>Where the prefiltered image (its x-derivative) is clipped, 1 to 63. Smaller makes the match less sensitive to lighting differences between the cameras and to strong edges, at the cost of detail.</source>
        <translation>Wo das vorgefilterte Bild (seine x-Ableitung) abgeschnitten wird, 1 bis 63. Kleiner macht den Vergleich unempfindlicher gegen Helligkeitsunterschiede zwischen den Kameras und gegen starke Kanten, auf Kosten von Details.</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="154"/>
        <source>%1: %2 (not applied)</source>
        <translation>%1: %2 (nicht übernommen)</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StereoTab</name>
    <message>
        <location filename="../ui/StereoTab.cpp" line="32"/>
        <source>SGBM HH</source>
        <translation>SGBM HH</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="34"/>
        <source>SGBM 3-way</source>
        <translation>SGBM 3-Wege</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="36"/>
        <source>BM</source>
        <translation>BM</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="38"/>
        <source>SGBM</source>
        <translation>SGBM</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="76"/>
        <source>Disparity</source>
        <translation>Disparität</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="78"/>
        <source>The matched disparity of the left image: red near, blue far, black unmatched. The white frame is the region matched at full quality around the target.</source>
        <translation>Die zugeordnete Disparität des linken Bildes: rot nah, blau fern, schwarz nicht zugeordnet. Der weiße Rahmen ist der Bereich um das Ziel, der in voller Qualität zugeordnet wird.</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="82"/>
        <location filename="../ui/StereoTab.cpp" line="159"/>
        <source>Right image</source>
        <translation>Rechtes Bild</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="101"/>
        <source>Colour scale: disparity in pixels over the searched range (depth = focal length × baseline / disparity)</source>
        <translation>Farbskala: Disparität in Pixeln über den Suchbereich (Tiefe = Brennweite × Basis / Disparität)</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="131"/>
        <source>Save to cell file</source>
        <translation>In Zelldatei speichern</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="134"/>
        <source>Writes these parameters into the cell file&apos;s stereo_matcher block (the rest of the file stays as it is); the cell opens with them next time.</source>
        <translation>Schreibt diese Parameter in den Block stereo_matcher der Zelldatei (der Rest der Datei bleibt, wie er ist); die Zelle öffnet beim nächsten Mal mit ihnen.</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="154"/>
        <source>This camera has no stereo matcher: its depth does not come from matching the left and right images (a ray-cast simulated camera, or a recording), so there is no disparity to show and no parameter to set. A stereo: camera, or a simulated scene with &quot;depth&quot;: &quot;matched&quot;, has them.</source>
        <translation>Diese Kamera hat keinen Stereo-Matcher: ihre Tiefe stammt nicht aus dem Vergleich des linken und rechten Bildes (eine simulierte Kamera mit Raycasting oder eine Aufzeichnung), also gibt es keine Disparität zu zeigen und keinen Parameter einzustellen. Eine stereo:-Kamera oder eine simulierte Szene mit &quot;depth&quot;: &quot;matched&quot; hat sie.</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="181"/>
        <source>Waiting for the first matched frame…</source>
        <translation>Warte auf das erste zugeordnete Bild…</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="238"/>
        <source>%1 % at the target</source>
        <translation>%1 % am Ziel</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="239"/>
        <source>no target measured</source>
        <translation>kein Ziel gemessen</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="242"/>
        <source>full frame at 1/%1 resolution %2 times a second, the target&apos;s region at full quality</source>
        <translation>Vollbild in 1/%1 Auflösung %2-mal pro Sekunde, der Bereich des Ziels in voller Qualität</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="246"/>
        <source>full frame at full quality %1 times a second</source>
        <translation>Vollbild in voller Qualität %1-mal pro Sekunde</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="249"/>
        <source>Matched: %1 % of the image, %2.
Stereo step: %3 ms (remap %4, match %5, reproject %6).
Matcher: %7, %8 disparities from %9, block %10; %11.</source>
        <translation>Zugeordnet: %1 % des Bildes, %2.
Stereoschritt: %3 ms (Entzerrung %4, Zuordnung %5, Rückprojektion %6).
Matcher: %7, %8 Disparitäten ab %9, Block %10; %11.</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="266"/>
        <source>This cell was read from no cell file: choose where to save it…</source>
        <translation>Diese Zelle stammt aus keiner Zelldatei: wählen Sie, wo sie gespeichert wird…</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="268"/>
        <source>Saving…</source>
        <translation>Speichere…</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="274"/>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="278"/>
        <source>Saved into %1</source>
        <translation>Gespeichert in %1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::TuningPanel</name>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="30"/>
        <source>Gains of the six loops</source>
        <translation>Reglerparameter der sechs Regelkreise</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="36"/>
        <source>Built-in profiles; &quot;paper&quot; holds the gains of the reference paper (Kp 0.2, Ki 0.001, Kd 0.11)</source>
        <translation>Eingebaute Profile; „paper“ enthält die Parameter des Referenz-Papers (Kp 0.2, Ki 0.001, Kd 0.11)</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="38"/>
        <source>Use</source>
        <translation>Verwenden</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="39"/>
        <source>Load the chosen built-in profile into the running loops</source>
        <translation>Das gewählte eingebaute Profil in die laufenden Regelkreise laden</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="40"/>
        <source>Load…</source>
        <translation>Laden…</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="41"/>
        <source>Load a gain profile from a JSON file</source>
        <translation>Ein Reglerprofil aus einer JSON-Datei laden</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="42"/>
        <source>Save as…</source>
        <translation>Speichern unter…</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="43"/>
        <source>Save the gains in the table as a JSON profile (written atomically)</source>
        <translation>Die Parameter der Tabelle als JSON-Profil speichern (atomar geschrieben)</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="50"/>
        <source>The profile the table shows, and whether it was edited</source>
        <translation>Das Profil, das die Tabelle zeigt, und ob es bearbeitet wurde</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="54"/>
        <source>Relay auto-tune</source>
        <translation>Relais-Auto-Tuning</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="64"/>
        <source>Step test</source>
        <translation>Sprungtest</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="71"/>
        <source>Profile: %1 (edited)</source>
        <translation>Profil: %1 (bearbeitet)</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="91"/>
        <source>Profile: %1 (auto-tuned)</source>
        <translation>Profil: %1 (auto-getunt)</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="99"/>
        <source>Profile: %1, loops at %2 Hz</source>
        <translation>Profil: %1, Regelkreise mit %2 Hz</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="122"/>
        <source>Loaded %1</source>
        <translation>%1 geladen</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="133"/>
        <source>Saved %1</source>
        <translation>%1 gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="142"/>
        <source>Load gain profile</source>
        <translation>Reglerprofil laden</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="142"/>
        <location filename="../ui/TuningPanel.cpp" line="153"/>
        <source>Gain profiles (*.json)</source>
        <translation>Reglerprofile (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="152"/>
        <source>Save gain profile</source>
        <translation>Reglerprofil speichern</translation>
    </message>
</context>
</TS>

<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="zh_CN">
<context>
    <name>CommandLine</name>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="14"/>
        <source>Window</source>
        <translation>窗口</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="15"/>
        <source>Headless runs</source>
        <translation>无窗口运行</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="16"/>
        <source>Cell and drivers</source>
        <translation>单元和驱动</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="17"/>
        <source>Calibration</source>
        <translation>标定</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="18"/>
        <source>Information</source>
        <translation>信息</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="22"/>
        <source>Run without a window, on the simulated cell (or over a recording with --driver playback:DIR).</source>
        <translation>不打开窗口运行，使用仿真单元（或用 --driver playback:DIR 处理录制数据）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="23"/>
        <source>Print the built-in scene names and exit.</source>
        <translation>列出内置场景名称后退出。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="24"/>
        <source>Print this help as a man page (roff) and exit.</source>
        <translation>以 man 手册页（roff）格式输出本帮助后退出。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="25"/>
        <source>Built-in scene name or scene JSON file.</source>
        <translation>内置场景名称或场景 JSON 文件。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="26"/>
        <source>Cell file (JSON; resources/cells/README.md) or built-in cell name: the camera and robot drivers, mount, limits, gains and perception settings of the cell.</source>
        <translation>单元文件（JSON；见 resources/cells/README.md）或内置单元名称：该单元的相机和机器人驱动、安装位姿、限值、增益和感知设置。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="27"/>
        <source>Driver URI: sim, sim:SCENE, playback:DIR, stereo:SOURCE (README).</source>
        <translation>驱动 URI：sim、sim:SCENE、playback:DIR、stereo:SOURCE（见 README）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="28"/>
        <source>Robot driver URI: egm:HOST:PORT (ABB EGM; HOST is the controller, PORT the local UDP port). The simulated camera then renders from the pose that robot reports.</source>
        <translation>机器人驱动 URI：egm:HOST:PORT（ABB EGM；HOST 为控制器，PORT 为本地 UDP 端口）。仿真相机随后按该机器人报告的位姿渲染。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="29"/>
        <source>Camera mount (flange -&gt; left camera) from a hand-eye calibration YAML.</source>
        <translation>从手眼标定 YAML 读取相机安装位姿（法兰 -&gt; 左相机）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="30"/>
        <source>Gain profile: built-in name or JSON file.</source>
        <translation>增益配置：内置名称或 JSON 文件。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="31"/>
        <source>Headless: run in real time, the simulated arm and camera on their own threads, as a run with --robot is (the figures to compare it with), instead of in lockstep.</source>
        <translation>无窗口：实时运行，仿真机械臂和相机各在自己的线程中，与使用 --robot 的运行相同（供对比的数据），而不是步进同步运行。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="32"/>
        <source>Headless and real time: run the threaded runtime (tracker and control threads) for S seconds tracking the scene&apos;s target, then print and report memory, frames, control ticks, tick jitter and latencies.</source>
        <translation>无窗口且实时：运行多线程运行时（跟踪线程和控制线程）S 秒，跟踪场景的目标，然后输出并报告内存、帧、控制周期、周期抖动和延迟。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="33"/>
        <source>Headless mode: track, contour, step or watch.</source>
        <translation>无窗口模式：track、contour、step 或 watch。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="34"/>
        <source>Simulated seconds to run (headless).</source>
        <translation>仿真运行的秒数（无窗口）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="35"/>
        <source>Random seed of the simulated cell.</source>
        <translation>仿真单元的随机种子。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="36"/>
        <source>Speed of the scene&apos;s moving target.</source>
        <translation>场景中运动目标的速度。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="37"/>
        <source>Write the run&apos;s JSON report to FILE.</source>
        <translation>将运行的 JSON 报告写入 FILE。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="38"/>
        <source>Record the frames seen into a new folder DIR.</source>
        <translation>将看到的帧录制到新文件夹 DIR。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="39"/>
        <source>Track this scene object instead of the default.</source>
        <translation>跟踪场景中的此对象，而非默认对象。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="40"/>
        <source>Step test axis: x y z roll pitch yaw.</source>
        <translation>阶跃测试轴：x y z roll pitch yaw。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="41"/>
        <source>Step amplitude, mm (x y z) or degrees.</source>
        <translation>阶跃幅值，mm（x y z）或度。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="42"/>
        <source>Set distance camera to target, mm.</source>
        <translation>相机到目标的设定距离，mm。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="43"/>
        <source>Contour start and end pixels.</source>
        <translation>轮廓的起点和终点像素。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="44"/>
        <source>Click the image at pixel X,Y (the window; headless, the first frame of a playback).</source>
        <translation>在像素 X,Y 处点击图像（窗口中；无窗口时为回放的第一帧）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="45"/>
        <source>Save the window to FILE (PNG) when --quit-after ends the run.</source>
        <translation>当 --quit-after 结束运行时，将窗口保存为 FILE（PNG）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="46"/>
        <source>Close the window after S seconds.</source>
        <translation>S 秒后关闭窗口。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="47"/>
        <source>Language of the window and of this help: en, de or zh_CN (a translation in share/vgr-operator/translations counts too). Default: the choice in View &gt; Language, else the system&apos;s.</source>
        <translation>窗口和本帮助的语言：en、de 或 zh_CN（share/vgr-operator/translations 中的翻译同样有效）。默认：视图 &gt; 语言 中的选择，否则为系统语言。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="48"/>
        <source>Calibrate the stereo pair from the board images in DIR (left-NNNN.png and right-NNNN.png, or sub-folders left/ and right/), then exit. Needs --board, --square and --output.</source>
        <translation>用 DIR 中的标定板图像（left-NNNN.png 和 right-NNNN.png，或子文件夹 left/ 和 right/）标定双目相机，然后退出。需要 --board、--square 和 --output。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="49"/>
        <source>Calibrate the camera mount (flange -&gt; left camera) on the simulated cell of --scenario: visit the generated poses, solve with all five methods, write the mount YAML that --camera-mount reads, then exit. Needs --board, --square and --output.</source>
        <translation>在 --scenario 的仿真单元上标定相机安装位姿（法兰 -&gt; 左相机）：依次到达生成的位姿，用全部五种方法求解，写出 --camera-mount 读取的安装位姿 YAML，然后退出。需要 --board、--square 和 --output。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="50"/>
        <source>Calibration board: inner corners (chessboard) or squares (ChArUco), e.g. 9x6.</source>
        <translation>标定板：内角点（棋盘格）或方格（ChArUco），如 9x6。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="51"/>
        <source>Side of the board&apos;s squares.</source>
        <translation>标定板方格的边长。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="52"/>
        <source>The board is a ChArUco board (DICT_5X5_100) with markers this big.</source>
        <translation>标定板为 ChArUco 板（DICT_5X5_100），标记为此尺寸。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="53"/>
        <source>Calibration YAML file to write.</source>
        <translation>要写入的标定 YAML 文件。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="54"/>
        <source>Keep K1, D1, K2, D2 of this calibration file; solve R and T only.</source>
        <translation>保留此标定文件中的 K1、D1、K2、D2；只求解 R 和 T。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="55"/>
        <source>Hand-eye: the left camera of this stereo calibration (else calibrated anew).</source>
        <translation>手眼：使用此双目标定的左相机（否则重新标定）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="56"/>
        <source>Hand-eye: poses to visit, 12 to 20 (16).</source>
        <translation>手眼：要到达的位姿数，12 到 20（16）。</translation>
    </message>
    <message>
        <location filename="../app/CommandLineOptions.cpp" line="97"/>
        <source>Operator application for a vision-guided robot: a stereo camera on the flange of a 6-axis arm tracks a clicked target or follows a surface contour.
Without options it opens the operator window on the simulated cell.</source>
        <translation>视觉引导机器人的操作程序：6 轴机械臂法兰上的双目相机跟踪点击的目标，或沿表面轮廓运动。
不带选项时，在仿真单元上打开操作窗口。</translation>
    </message>
</context>
<context>
    <name>GuiMain</name>
    <message>
        <location filename="../app/GuiMain.cpp" line="103"/>
        <source>%1

Opening the simulated cell instead.</source>
        <translation>%1

改为打开仿真单元。</translation>
    </message>
</context>
<context>
    <name>LanguageMenu</name>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="16"/>
        <source>The new language is used when vgr-operator starts again.</source>
        <translation>新语言将在下次启动 vgr-operator 时生效。</translation>
    </message>
</context>
<context>
    <name>ObservationView</name>
    <message>
        <location filename="../ui/ObservationView.cpp" line="73"/>
        <source>position predicted: target hidden</source>
        <translation>位置为预测值：目标被遮挡</translation>
    </message>
    <message>
        <location filename="../ui/ObservationView.cpp" line="80"/>
        <source>%1 predicted</source>
        <translation>%1 为预测值</translation>
    </message>
</context>
<context>
    <name>QObject</name>
    <message>
        <location filename="../ui/CellMenu.cpp" line="14"/>
        <source>Cell files (*.json)</source>
        <translation>单元文件 (*.json)</translation>
    </message>
</context>
<context>
    <name>SelectionFeedback</name>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="15"/>
        <source>Selecting the target at (%1, %2)…</source>
        <translation>正在选择 (%1, %2) 处的目标…</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="31"/>
        <source>No answer to the click at %1: no new camera frame came</source>
        <translation>点击 %1 无响应：没有新的相机帧</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="35"/>
        <source>Target selected at %1: tracking</source>
        <translation>已选择 %1 处的目标：跟踪中</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="39"/>
        <source>Target selected at %1: press Start to track</source>
        <translation>已选择 %1 处的目标：按“开始”进行跟踪</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="46"/>
        <source>Target selected at %1, but the robot is not tracking: %2</source>
        <translation>已选择 %1 处的目标，但机器人未在跟踪：%2</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="57"/>
        <source>Nothing selected at %1</source>
        <translation>%1 处未选中任何目标</translation>
    </message>
    <message>
        <location filename="../ui/SelectionFeedback.cpp" line="58"/>
        <source>Nothing selected at %1: %2</source>
        <translation>%1 处未选中任何目标：%2</translation>
    </message>
</context>
<context>
    <name>vgr::app::StereoTabBinding</name>
    <message>
        <location filename="../app/StereoTabBinding.cpp" line="57"/>
        <source>This cell was read from no cell file: Cell → Save writes it whole, with these parameters.</source>
        <translation>此单元并非读自单元文件：单元 → 保存会将其完整写出，并带上这些参数。</translation>
    </message>
</context>
<context>
    <name>vgr::ui::AutotunePanel</name>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="21"/>
        <source>The axis to identify with a relay experiment</source>
        <translation>用继电器实验辨识的轴</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="22"/>
        <source>Auto-tune</source>
        <translation>自整定</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="24"/>
        <source>Run a relay experiment on this axis (the robot oscillates a little around the current target) and propose gains</source>
        <translation>在此轴上运行继电器实验（机器人在当前目标附近小幅振荡）并给出建议增益</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="29"/>
        <source>Progress of the relay experiment</source>
        <translation>继电器实验进度</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="30"/>
        <source>No auto-tune run yet</source>
        <translation>尚未运行自整定</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="33"/>
        <source>Ultimate gain Ku and period Tu found by the relay, and the gains proposed from them; the dotted curve in the chart is their predicted step response</source>
        <translation>继电器实验得到的临界增益 Ku 和周期 Tu，以及由此给出的建议增益；图中点线为其预测的阶跃响应</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="36"/>
        <source>Apply</source>
        <translation>应用</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="38"/>
        <source>Put the proposed gains into the table and the running loop</source>
        <translation>将建议增益写入表格和正在运行的控制回路</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="63"/>
        <source>Relay experiment on %1 running…</source>
        <translation>%1 的继电器实验进行中…</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="67"/>
        <source>Auto-tune of %1 failed: %2</source>
        <translation>%1 的自整定失败：%2</translation>
    </message>
    <message>
        <location filename="../ui/AutotunePanel.cpp" line="73"/>
        <source>%1: Ku = %2, Tu = %3 s  →  proposed Kp %4, Ki %5, Kd %6</source>
        <translation>%1：Ku = %2，Tu = %3 s  →  建议 Kp %4，Ki %5，Kd %6</translation>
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
        <translation>ChArUco，标记</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="27"/>
        <source>A ChArUco board (DICT_5X5_100), counted by its squares</source>
        <translation>ChArUco 标定板（DICT_5X5_100），按方格计数</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="31"/>
        <source>Board</source>
        <translation>标定板</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="35"/>
        <source>squares of</source>
        <translation>方格边长</translation>
    </message>
    <message>
        <location filename="../ui/CalibrationBoardEditor.cpp" line="41"/>
        <source>A chessboard is counted by its inner corners (e.g. 9×6), a ChArUco board by its squares</source>
        <translation>棋盘格按内角点计数（如 9×6），ChArUco 标定板按方格计数</translation>
    </message>
</context>
<context>
    <name>vgr::ui::CellMenu</name>
    <message>
        <location filename="../ui/CellMenu.cpp" line="29"/>
        <source>&amp;Open cell…</source>
        <translation>打开单元(&amp;O)…</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="32"/>
        <source>Open a cell file: its drivers, mount, limits, gains and perception</source>
        <translation>打开单元文件：驱动、安装位姿、限值、增益和感知设置</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="34"/>
        <source>Open &amp;recent</source>
        <translation>最近打开(&amp;R)</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="36"/>
        <source>&amp;Save cell</source>
        <translation>保存单元(&amp;S)</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="39"/>
        <source>Save the cell with the gains and settings in use into its file</source>
        <translation>将当前使用的增益和设置保存到单元文件</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="46"/>
        <source>Save cell &amp;as…</source>
        <translation>单元另存为(&amp;A)…</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="66"/>
        <source>Cell not saved: %1</source>
        <translation>单元未保存：%1</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="67"/>
        <location filename="../ui/CellMenu.cpp" line="86"/>
        <source>Save cell</source>
        <translation>保存单元</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="72"/>
        <source>Cell saved to %1</source>
        <translation>单元已保存到 %1</translation>
    </message>
    <message>
        <location filename="../ui/CellMenu.cpp" line="76"/>
        <source>Open cell</source>
        <translation>打开单元</translation>
    </message>
</context>
<context>
    <name>vgr::ui::CloudView</name>
    <message>
        <location filename="../ui/CloudView.cpp" line="19"/>
        <source>Point cloud, coloured by depth; target points in magenta, its plane and normal in yellow, the contour path in green. Left drag: rotate; right drag or wheel: zoom; middle drag or Shift + left drag: pan.</source>
        <translation>点云按深度着色；目标点为品红色，其平面和法线为黄色，轮廓路径为绿色。左键拖动：旋转；右键拖动或滚轮：缩放；中键拖动或 Shift + 左键拖动：平移。</translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="27"/>
        <source>Reset view</source>
        <translation>重置视图</translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="28"/>
        <source>Look at the whole cloud again from behind the camera</source>
        <translation>从相机后方重新查看整个点云</translation>
    </message>
    <message>
        <location filename="../ui/CloudView.cpp" line="89"/>
        <source>No point cloud yet</source>
        <translation>尚无点云</translation>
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
        <translation>大小</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="15"/>
        <source>Skew</source>
        <translation>倾斜</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="16"/>
        <source>Where the board has been across the image</source>
        <translation>标定板在图像横向上到过的位置</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="17"/>
        <source>Where the board has been down the image</source>
        <translation>标定板在图像纵向上到过的位置</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="18"/>
        <source>How much of the image the board has filled, near and far</source>
        <translation>标定板占满图像的程度，近处和远处</translation>
    </message>
    <message>
        <location filename="../ui/CoverageBars.cpp" line="19"/>
        <source>How far the board has been tilted from facing the camera</source>
        <translation>标定板相对正对相机倾斜了多少</translation>
    </message>
</context>
<context>
    <name>vgr::ui::DriverDialog</name>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="22"/>
        <source>Cell file %1</source>
        <translation>单元文件 %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="23"/>
        <source>Built-in cell %1 (simulated camera and arm)</source>
        <translation>内置单元 %1（仿真相机和机械臂）</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="25"/>
        <source>Simulated cell — default scene</source>
        <translation>仿真单元 — 默认场景</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="26"/>
        <source>Simulated cell — scene %1</source>
        <translation>仿真单元 — 场景 %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="28"/>
        <source>Playback of recording %1</source>
        <translation>回放录制 %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="29"/>
        <source>ABB robot over EGM at %1</source>
        <translation>通过 EGM 连接的 ABB 机器人，地址 %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="30"/>
        <source>Stereo camera %1</source>
        <translation>双目相机 %1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="36"/>
        <source>Connect to a cell</source>
        <translation>连接到单元</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="38"/>
        <source>Choose the cell to connect to:</source>
        <translation>选择要连接的单元：</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="40"/>
        <source>Drivers this build offers. The simulated cell needs no hardware</source>
        <translation>此版本提供的驱动。仿真单元无需硬件</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="53"/>
        <source>or type a driver URI, e.g. sim:/path/scene.json</source>
        <translation>或输入驱动 URI，如 sim:/path/scene.json</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="55"/>
        <source>cell:NAME_OR_FILE, sim:NAME_OR_FILE, playback:DIR. Overrides the list when not empty</source>
        <translation>cell:NAME_OR_FILE、sim:NAME_OR_FILE、playback:DIR。不为空时优先于列表</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="58"/>
        <source>Cell file…</source>
        <translation>单元文件…</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="59"/>
        <source>Pick a cell JSON file (resources/cells/README.md)</source>
        <translation>选择单元 JSON 文件（resources/cells/README.md）</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="60"/>
        <source>Scene file…</source>
        <translation>场景文件…</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="61"/>
        <source>Pick a scene JSON file for the simulated cell</source>
        <translation>为仿真单元选择场景 JSON 文件</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="62"/>
        <source>Recording…</source>
        <translation>录制…</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="65"/>
        <source>Pick a recording&apos;s folder (made with Record or --record) to play it back</source>
        <translation>选择录制的文件夹（由“录制”或 --record 生成）进行回放</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="78"/>
        <source>Connect</source>
        <translation>连接</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="81"/>
        <source>Will connect to: %1</source>
        <translation>将连接到：%1</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="89"/>
        <source>Cell file</source>
        <translation>单元文件</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="89"/>
        <source>Cells (*.json)</source>
        <translation>单元 (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="110"/>
        <source>Scene file</source>
        <translation>场景文件</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="110"/>
        <source>Scenes (*.json)</source>
        <translation>场景 (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/DriverDialog.cpp" line="120"/>
        <source>Recording folder</source>
        <translation>录制文件夹</translation>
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
        <translation>D 滤波 (s)</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Output limit</source>
        <translation>输出限值</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="37"/>
        <source>Rate limit</source>
        <translation>变化率限值</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="39"/>
        <source>Proportional gain: command per unit of error</source>
        <translation>比例增益：每单位误差的指令量</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="40"/>
        <source>Integral gain: removes steady-state error</source>
        <translation>积分增益：消除稳态误差</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="41"/>
        <source>Derivative gain: damps transients</source>
        <translation>微分增益：抑制瞬态</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="42"/>
        <source>Time constant of the low-pass filter on the measured derivative, seconds</source>
        <translation>测得导数上低通滤波器的时间常数，秒</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="43"/>
        <source>Largest command: mm/s for x, y, z; deg/s for roll, pitch, yaw; 0 = none</source>
        <translation>最大指令：x、y、z 为 mm/s；roll、pitch、yaw 为 deg/s；0 = 不限</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="44"/>
        <source>Largest change of the command per second: mm/s² or deg/s²; 0 = none</source>
        <translation>指令每秒最大变化：mm/s² 或 deg/s²；0 = 不限</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="50"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="50"/>
        <source>deg</source>
        <translation>度</translation>
    </message>
    <message>
        <location filename="../ui/GainTable.cpp" line="57"/>
        <source>Gains of the six loops. Double-click a cell to edit; the change applies to the running loops at once</source>
        <translation>六个回路的增益。双击单元格编辑；修改立即作用于正在运行的回路</translation>
    </message>
</context>
<context>
    <name>vgr::ui::HandEyeCalibrationDialog</name>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="42"/>
        <source>Hand-eye calibration</source>
        <translation>手眼标定</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="65"/>
        <source>Stereo calibration…</source>
        <translation>双目标定…</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="66"/>
        <source>Measure the board with the left camera of this calibration</source>
        <translation>用此标定的左相机测量标定板</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="75"/>
        <source>Poses</source>
        <translation>位姿</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="78"/>
        <source>Propose poses</source>
        <translation>生成位姿</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="80"/>
        <source>Tilts about the board the camera sees now, checked against the workspace and speed limits</source>
        <translation>围绕相机当前看到的标定板倾斜，已按工作空间和速度限值检查</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="82"/>
        <source>Run poses</source>
        <translation>运行位姿</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="83"/>
        <source>Visit the poses and take a sample at each (STOP, Esc or Space stops)</source>
        <translation>依次到达各位姿并在每个位姿采样（停止、Esc 或空格可停止）</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="84"/>
        <source>STOP</source>
        <translation>停止</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="94"/>
        <source>Jog by</source>
        <translation>点动</translation>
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
        <translation>沿工具自身的轴平移或绕其旋转</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="115"/>
        <source>Take sample</source>
        <translation>采样</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="116"/>
        <source>Take the board as seen now, at the robot&apos;s pose (it must stand still)</source>
        <translation>以机器人当前位姿采集标定板图像（机器人须静止）</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="129"/>
        <source>Solve</source>
        <translation>求解</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="131"/>
        <source>Save mount…</source>
        <translation>保存安装位姿…</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="132"/>
        <source>Write the chosen mount as the YAML --camera-mount reads</source>
        <translation>将所选安装位姿写为 --camera-mount 读取的 YAML</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="133"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="154"/>
        <source>STOP sent</source>
        <translation>已发送停止</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="180"/>
        <source>Bring the board into view, then Propose poses</source>
        <translation>将标定板移入视野，然后生成位姿</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="195"/>
        <source>Camera: the left camera of the stereo calibration (RMS %1 px)</source>
        <translation>相机：双目标定的左相机（RMS %1 px）</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="197"/>
        <source>Camera: calibrated from the samples when solving (or load a stereo calibration)</source>
        <translation>相机：求解时由样本标定（或加载双目标定）</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="209"/>
        <source>Stereo calibration</source>
        <translation>双目标定</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="210"/>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="510"/>
        <source>Calibration (*.yaml *.yml)</source>
        <translation>标定文件 (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="244"/>
        <source>Pose %1 of %2: %3</source>
        <translation>位姿 %1 / %2：%3</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="249"/>
        <source>Poses done, samples: %n; Solve</source>
        <translation>
            <numerusform>位姿完成，样本 %n 个；请求解</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="252"/>
        <source>Poses stopped at pose %1: %2</source>
        <translation>在位姿 %1 处停止：%2</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="272"/>
        <source>Solve with all five methods</source>
        <translation>用全部五种方法求解</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="273"/>
        <source>Needs at least 5 samples</source>
        <translation>至少需要 5 个样本</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="309"/>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="319"/>
        <source>Cannot propose poses: %1</source>
        <translation>无法生成位姿：%1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="324"/>
        <source>Poses proposed: %n, about the board %1 mm away; Run poses</source>
        <translation>
            <numerusform>已生成 %n 个位姿，围绕 %1 mm 外的标定板；请运行位姿</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="338"/>
        <source>No sample here: %1</source>
        <translation>此处无样本：%1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="342"/>
        <source>Samples: %n</source>
        <translation>
            <numerusform>样本：%n</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="363"/>
        <source>Moving to the first pose</source>
        <translation>正在前往第一个位姿</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="400"/>
        <source>The robot is moving: take the sample when it stands still</source>
        <translation>机器人正在运动：静止后再采样</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="421"/>
        <source>Stereo calibration from the samples: %1</source>
        <translation>由样本进行双目标定：%1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="443"/>
        <source>Solving (samples: %n)…</source>
        <translation>
            <numerusform>正在求解（样本 %n 个）…</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="451"/>
        <source>Cannot solve: %1</source>
        <translation>无法求解：%1</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="456"/>
        <source> (calibrated from these samples)</source>
        <translation>（由这些样本标定）</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="463"/>
        <source>Solved (samples: %n)</source>
        <translation>
            <numerusform>已求解（样本 %n 个）</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="469"/>
        <source>Not solved yet</source>
        <translation>尚未求解</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="475"/>
        <source>Chosen: %1. Camera in flange: %2, %3, %4 mm; roll %5°, pitch %6°, yaw %7°</source>
        <translation>已选：%1。相机在法兰中：%2, %3, %4 mm；roll %5°，pitch %6°，yaw %7°</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="492"/>
        <source>%1: refused, %2</source>
        <translation>%1：被拒绝，%2</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="501"/>
        <source>Nothing solved yet</source>
        <translation>尚未求解任何结果</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="503"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="508"/>
        <source>Save the camera mount</source>
        <translation>保存相机安装位姿</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="520"/>
        <source>Live: no board in view (%1)</source>
        <translation>实时：视野中没有标定板（%1）</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="524"/>
        <source>Live: board found, %1 corners; its axes: x red, y green, z blue</source>
        <translation>实时：已找到标定板，%1 个角点；坐标轴：x 红，y 绿，z 蓝</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeCalibrationDialog.cpp" line="526"/>
        <source>Live: board found, %1 corners</source>
        <translation>实时：已找到标定板，%1 个角点</translation>
    </message>
</context>
<context>
    <name>vgr::ui::HandEyeSolutionTable</name>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>Method</source>
        <translation>方法</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>AX−XB mm</source>
        <translation>AX−XB mm</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>AX−XB deg</source>
        <translation>AX−XB 度</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>At board mm</source>
        <translation>标定板处 mm</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="24"/>
        <source>Reprojection px</source>
        <translation>重投影 px</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="31"/>
        <source>The best (smallest mismatch at the board) is preselected; select another row to save that method&apos;s mount</source>
        <translation>已预选最佳方法（标定板处偏差最小）；选择其他行可保存该方法的安装位姿</translation>
    </message>
    <message>
        <location filename="../ui/HandEyeSolutionTable.cpp" line="55"/>
        <source>failed: %1</source>
        <translation>失败：%1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::ImageView</name>
    <message>
        <location filename="../ui/ImageView.cpp" line="34"/>
        <source>Left image. Click to pick. Wheel: zoom about the cursor; right or middle drag: pan; right double-click: fit the whole image.</source>
        <translation>左图像。点击进行选取。滚轮：以光标为中心缩放；右键或中键拖动：平移；右键双击：显示整幅图像。</translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="125"/>
        <source>No image from the camera yet</source>
        <translation>尚无相机图像</translation>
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
        <translation>终点</translation>
    </message>
    <message>
        <location filename="../ui/ImageView.cpp" line="251"/>
        <source>Start</source>
        <translation>起点</translation>
    </message>
</context>
<context>
    <name>vgr::ui::LanguageMenu</name>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="21"/>
        <source>&amp;Language</source>
        <translation>语言(&amp;L)</translation>
    </message>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="25"/>
        <source>&amp;System default</source>
        <translation>系统默认(&amp;S)</translation>
    </message>
    <message>
        <location filename="../ui/LanguageMenu.cpp" line="58"/>
        <source>Language</source>
        <translation>语言</translation>
    </message>
</context>
<context>
    <name>vgr::ui::LiveBoardView</name>
    <message>
        <location filename="../ui/LiveBoardView.cpp" line="10"/>
        <source>waiting for the camera…</source>
        <translation>正在等待相机…</translation>
    </message>
    <message>
        <location filename="../ui/LiveBoardView.cpp" line="53"/>
        <source>Board found: %1 corners</source>
        <translation>已找到标定板：%1 个角点</translation>
    </message>
    <message>
        <location filename="../ui/LiveBoardView.cpp" line="54"/>
        <source>No board: %1</source>
        <translation>没有标定板：%1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::LoopStatusBar</name>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="16"/>
        <source>disconnected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="18"/>
        <source>idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="20"/>
        <source>moving</source>
        <translation>运动中</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="22"/>
        <source>fault</source>
        <translation>故障</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="30"/>
        <source>Frames per second delivered by the camera</source>
        <translation>相机每秒提供的帧数</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="30"/>
        <source>Camera 000.0 fps</source>
        <translation>相机 000.0 fps</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="32"/>
        <source>Time perception took for the newest frame</source>
        <translation>处理最新一帧所用的感知时间</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="32"/>
        <source>Perception 000.0 ms</source>
        <translation>感知 000.0 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="33"/>
        <source>Control loop rate and its jitter (standard deviation of the period)</source>
        <translation>控制回路频率及其抖动（周期的标准差）</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="34"/>
        <source>Control 0000.0 Hz ± 00.00 ms</source>
        <translation>控制 0000.0 Hz ± 00.00 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="35"/>
        <source>From image capture to the robot command computed from it</source>
        <translation>从图像采集到据此计算出的机器人指令</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="36"/>
        <source>Latency 0000 ms</source>
        <translation>延迟 0000 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="37"/>
        <source>Robot link health and robot mode</source>
        <translation>机器人连接状态和机器人模式</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="37"/>
        <source>Robot: link DOWN, disconnected</source>
        <translation>机器人：连接 断开，未连接</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="38"/>
        <source>The robot controller&apos;s link</source>
        <translation>机器人控制器的连接</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="39"/>
        <source>Robot: link OK, moving · EGM 192.168.125.1:6510 · 250 Hz ± 0.19 ms · last 2 ms</source>
        <translation>机器人：连接 正常，运动中 · EGM 192.168.125.1:6510 · 250 Hz ± 0.19 ms · 最近 2 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="43"/>
        <source>Commands limited by the safety limits, and ticks the watchdog held because the observation or robot state was stale</source>
        <translation>被安全限值限制的指令，以及因观测或机器人状态过期而由看门狗保持的周期</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="45"/>
        <source>Clamped 000000 · Holds 000000</source>
        <translation>限幅 000000 · 保持 000000</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="59"/>
        <source>Camera %1 fps</source>
        <translation>相机 %1 fps</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="61"/>
        <source>Perception %1 ms</source>
        <translation>感知 %1 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="62"/>
        <source>Control %1 Hz ± %2 ms</source>
        <translation>控制 %1 Hz ± %2 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="66"/>
        <source>Latency %1 ms</source>
        <translation>延迟 %1 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="69"/>
        <source>Robot: link %1, %2</source>
        <translation>机器人：连接 %1，%2</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="70"/>
        <source>OK</source>
        <translation>正常</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="70"/>
        <source>DOWN</source>
        <translation>断开</translation>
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
        <translation> · 最近 %1 ms</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="89"/>
        <source> · no message yet</source>
        <translation> · 尚无消息</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="91"/>
        <source>motors %1 · %2 %3 · %4 %5</source>
        <translation>电机 %1 · %2 %3 · %4 %5</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="96"/>
        <source>The robot controller&apos;s link: address, motors, %1 and %2 states, messages per second with the jitter of their interval, and the age of the newest message.</source>
        <translation>机器人控制器的连接：地址、电机、%1 和 %2 状态、每秒消息数及其间隔抖动、最新消息的时长。</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="101"/>
        <source>
Answer time (message received to answer sent): median %1 ms, 99th percentile %2 ms.</source>
        <translation>
应答时间（收到消息到发出应答）：中位数 %1 ms，第 99 百分位 %2 ms。</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="105"/>
        <source>
Datagrams ignored (malformed or from another address): %1.</source>
        <translation>
忽略的数据报（格式错误或来自其他地址）：%1。</translation>
    </message>
    <message>
        <location filename="../ui/LoopStatusBar.cpp" line="111"/>
        <source>Clamped %1 · Holds %2</source>
        <translation>限幅 %1 · 保持 %2</translation>
    </message>
</context>
<context>
    <name>vgr::ui::MainWindow</name>
    <message>
        <location filename="../ui/MainWindow.cpp" line="53"/>
        <source>VGR Operator</source>
        <translation>VGR 操作台</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="73"/>
        <location filename="../ui/MainWindow.cpp" line="107"/>
        <source>Point cloud</source>
        <translation>点云</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="74"/>
        <source>Tuning</source>
        <translation>调参</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="75"/>
        <source>The measured cloud, the target and the contour path</source>
        <translation>测得的点云、目标和轮廓路径</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="76"/>
        <source>Gains, relay auto-tune and step tests (Ctrl+T)</source>
        <translation>增益、继电器自整定和阶跃测试（Ctrl+T）</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="78"/>
        <source>Stereo</source>
        <translation>立体</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="80"/>
        <source>The stereo matcher: disparity, right image, timing and parameters (Ctrl+D)</source>
        <translation>立体匹配器：视差、右图像、耗时和参数（Ctrl+D）</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="110"/>
        <source>Tuning panel</source>
        <translation>调参面板</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="114"/>
        <source>Stereo matcher</source>
        <translation>立体匹配器</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="139"/>
        <location filename="../ui/MainWindow.cpp" line="143"/>
        <source>Click the contour start point</source>
        <translation>点击轮廓起点</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="144"/>
        <source>Click to move the nearer point, or press Start</source>
        <translation>点击以移动较近的点，或按“开始”</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="146"/>
        <location filename="../ui/MainWindow.cpp" line="186"/>
        <source>Click the target to track</source>
        <translation>点击要跟踪的目标</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="149"/>
        <source>Set up the step test in the tuning panel, then press Start</source>
        <translation>在调参面板中设置阶跃测试，然后按“开始”</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="156"/>
        <source>Drag on the image to move the plate; untoggle to pick again</source>
        <translation>在图像上拖动以移动板；取消切换后可再次选取</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="192"/>
        <source>Overlays</source>
        <translation>叠加层</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="204"/>
        <source>Band-pass mask</source>
        <translation>带通掩膜</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="205"/>
        <source>Show the pixels inside the height band around the target</source>
        <translation>显示目标周围高度带内的像素</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="207"/>
        <source>Candidates</source>
        <translation>候选</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="208"/>
        <source>Show every candidate blob with its id, score and why the chosen one won</source>
        <translation>显示每个候选区域及其编号、得分，以及所选区域胜出的原因</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="211"/>
        <source>Prediction</source>
        <translation>预测</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="212"/>
        <source>Show where the target is predicted while it is not seen</source>
        <translation>显示目标不可见时的预测位置</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="214"/>
        <source>Axes</source>
        <translation>轴线</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="214"/>
        <source>Show the measured major (orange) and minor (blue) axes</source>
        <translation>显示测得的长轴（橙色）和短轴（蓝色）</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="235"/>
        <source>Fit image</source>
        <translation>适应图像</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="237"/>
        <source>Show the whole image again (Ctrl+0)</source>
        <translation>重新显示整幅图像（Ctrl+0）</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="239"/>
        <source>Reset cloud view</source>
        <translation>重置点云视图</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="242"/>
        <source>Frame the current cloud again, seen from behind the camera (Ctrl+R)</source>
        <translation>从相机后方重新框定当前点云（Ctrl+R）</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="245"/>
        <source>Recording</source>
        <translation>录制</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="252"/>
        <source>&amp;Cell</source>
        <translation>单元(&amp;C)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="258"/>
        <source>&amp;Connect to…</source>
        <translation>连接到(&amp;C)…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="260"/>
        <source>Choose the camera and robot drivers (simulated cell or real)</source>
        <translation>选择相机和机器人驱动（仿真单元或真实设备）</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="262"/>
        <source>&amp;Record…</source>
        <translation>录制(&amp;E)…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="265"/>
        <source>Record the live camera into a new folder under the one you choose</source>
        <translation>将实时相机图像录制到所选文件夹下的新文件夹中</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="268"/>
        <source>Calibrate &amp;stereo…</source>
        <translation>双目标定(&amp;T)…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="270"/>
        <source>Guided stereo calibration over the live camera</source>
        <translation>使用实时相机的引导式双目标定</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="272"/>
        <source>Calibrate &amp;hand-eye…</source>
        <translation>手眼标定(&amp;H)…</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="274"/>
        <source>Camera-to-flange calibration: the robot visits poses about the board</source>
        <translation>相机到法兰的标定：机器人围绕标定板依次到达各位姿</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="277"/>
        <source>&amp;Quit</source>
        <translation>退出(&amp;Q)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="280"/>
        <source>&amp;View</source>
        <translation>视图(&amp;V)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="281"/>
        <source>&amp;Help</source>
        <translation>帮助(&amp;H)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="282"/>
        <source>&amp;Keys and mouse</source>
        <translation>按键与鼠标(&amp;K)</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="285"/>
        <source>Keys and mouse</source>
        <translation>按键与鼠标</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="286"/>
        <source>Esc or Space: STOP (anywhere, always)
Image: left click picks; wheel zooms; right or middle drag pans; right double-click or Ctrl+0 fits
Cloud: left drag rotates; right drag or wheel zooms; middle or Shift+left drag pans; Ctrl+R or Reset view frames the current cloud again
Ctrl+1..4: band-pass mask, candidates, prediction, axes
Ctrl+L: point cloud; Ctrl+T: tuning panel; Ctrl+K: connect to another cell
Ctrl+O: open a cell file; Ctrl+S: save the cell with the gains in use</source>
        <translation>Esc 或空格：停止（任何地方，任何时候）
图像：左键点击选取；滚轮缩放；右键或中键拖动平移；右键双击或 Ctrl+0 显示整幅图像
点云：左键拖动旋转；右键拖动或滚轮缩放；中键或 Shift+左键拖动平移；Ctrl+R 或“重置视图”重新框定当前点云
Ctrl+1..4：带通掩膜、候选、预测、轴线
Ctrl+L：点云；Ctrl+T：调参面板；Ctrl+K：连接到其他单元
Ctrl+O：打开单元文件；Ctrl+S：以当前增益保存单元</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="355"/>
        <source>not connected</source>
        <translation>未连接</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="402"/>
        <source>robot held %1 % of the time</source>
        <translation>机器人有 %1 % 的时间被保持</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="464"/>
        <source>Step mode: clicks do nothing; use Track or Contour to pick</source>
        <translation>阶跃模式：点击无效；请用“跟踪”或“轮廓”进行选取</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="521"/>
        <source>Start set; click the end point</source>
        <translation>起点已设置；请点击终点</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="527"/>
        <source>Path set; press Start to run it, or click to move the nearer point</source>
        <translation>路径已设置；按“开始”运行，或点击以移动较近的点</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="533"/>
        <source>Start point moved</source>
        <translation>起点已移动</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="533"/>
        <source>End point moved</source>
        <translation>终点已移动</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="544"/>
        <source>Click the target in the image first</source>
        <translation>请先在图像中点击目标</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="551"/>
        <source>Pick the start and the end point first</source>
        <translation>请先选取起点和终点</translation>
    </message>
    <message>
        <location filename="../ui/MainWindow.cpp" line="566"/>
        <source>STOP sent</source>
        <translation>已发送停止</translation>
    </message>
</context>
<context>
    <name>vgr::ui::ModeBar</name>
    <message>
        <location filename="../ui/ModeBar.cpp" line="15"/>
        <source>Idle</source>
        <translation>空闲</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="17"/>
        <source>Tracking</source>
        <translation>跟踪中</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="19"/>
        <source>Target lost</source>
        <translation>目标丢失</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="21"/>
        <source>Contour: approaching start</source>
        <translation>轮廓：正在接近起点</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="23"/>
        <source>Contour running</source>
        <translation>轮廓运行中</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="25"/>
        <location filename="../ui/ModeBar.cpp" line="93"/>
        <source>Step test</source>
        <translation>阶跃测试</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="27"/>
        <source>Auto-tune</source>
        <translation>自整定</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="29"/>
        <source>Calibrating</source>
        <translation>标定中</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="31"/>
        <source>FAULT</source>
        <translation>故障</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="33"/>
        <source>Unknown</source>
        <translation>未知</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="64"/>
        <source>robot state</source>
        <translation>机器人状态</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="64"/>
        <source>camera data</source>
        <translation>相机数据</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="67"/>
        <source>no %1</source>
        <translation>无%1</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="68"/>
        <source>%1 %2 ms old</source>
        <translation>%1已过 %2 ms</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="69"/>
        <source>Robot held %1 % of the time: %2 (limit %3 ms)</source>
        <translation>机器人有 %1 % 的时间被保持：%2（限值 %3 ms）</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="87"/>
        <source>Track</source>
        <translation>跟踪</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="88"/>
        <source>A click on the image selects the target (height sampled in a 5×5 window) and the robot follows it</source>
        <translation>点击图像即选择目标（在 5×5 窗口中采样高度），机器人随之跟踪</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="90"/>
        <source>Contour</source>
        <translation>轮廓</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="91"/>
        <source>The first click sets the start point, the second the end point; later clicks move the nearer point. Start runs the path</source>
        <translation>第一次点击设置起点，第二次设置终点；之后的点击移动较近的点。“开始”运行路径</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="94"/>
        <source>Start runs the step test set up in the tuning panel; the other axes are held</source>
        <translation>“开始”运行在调参面板中设置的阶跃测试；其他轴保持不动</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="110"/>
        <source>Start on click</source>
        <translation>点击即开始</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="112"/>
        <source>Checked: tracking starts as soon as the target is clicked (as in the paper). Unchecked: a click only selects; Start begins tracking</source>
        <translation>勾选：点击目标后立即开始跟踪（与论文相同）。不勾选：点击只做选择；按“开始”才开始跟踪</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="120"/>
        <source>Clear points</source>
        <translation>清除点</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="121"/>
        <source>Forget the contour start and end points and pick them again</source>
        <translation>清除轮廓起点和终点并重新选取</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="127"/>
        <source>Move plate</source>
        <translation>移动板</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="131"/>
        <source>Simulated cell: drag on the image to move the hand-held target, as the operator moved the Perspex plate in the paper</source>
        <translation>仿真单元：在图像上拖动以移动手持目标，如论文中操作员移动有机玻璃板那样</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="136"/>
        <source>Start</source>
        <translation>开始</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="156"/>
        <source>STOP</source>
        <translation>停止</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="159"/>
        <source>Stop the robot now (Esc or Space). Always available</source>
        <translation>立即停止机器人（Esc 或空格）。始终可用</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="184"/>
        <source>Start tracking the selected target</source>
        <translation>开始跟踪所选目标</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="187"/>
        <source>Run the contour from the start point to the end point</source>
        <translation>从起点到终点运行轮廓</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="190"/>
        <source>Run the step test set up in the tuning panel</source>
        <translation>运行在调参面板中设置的阶跃测试</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="202"/>
        <source>select a target</source>
        <translation>请选择目标</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="203"/>
        <source>recording</source>
        <translation>记录中</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="204"/>
        <source>relay running</source>
        <translation>继电器实验进行中</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="205"/>
        <source>contour: settling over the end point</source>
        <translation>轮廓：在终点上方稳定</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="206"/>
        <source>contour finished: reached the end point</source>
        <translation>轮廓完成：已到达终点</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="207"/>
        <source>step test finished</source>
        <translation>阶跃测试完成</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="208"/>
        <source>calibration moves done: back at the start pose</source>
        <translation>标定运动完成：已回到起始位姿</translation>
    </message>
    <message>
        <location filename="../ui/ModeBar.cpp" line="240"/>
        <source>What the cell is doing now, and why when it is not:
%1</source>
        <translation>单元当前在做什么，以及未按预期时的原因：
%1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::PlaybackBar</name>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="28"/>
        <source>One frame back (pauses)</source>
        <translation>后退一帧（暂停）</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="29"/>
        <location filename="../ui/PlaybackBar.cpp" line="104"/>
        <source>Pause</source>
        <translation>暂停</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="31"/>
        <source>One frame forward (pauses)</source>
        <translation>前进一帧（暂停）</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="33"/>
        <source>Playback speed, times the recorded frame rate</source>
        <translation>回放速度，录制帧率的倍数</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="35"/>
        <source>%1×</source>
        <translation>%1×</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="36"/>
        <source>As fast as possible</source>
        <translation>尽可能快</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="39"/>
        <source>Position in the recording: drag, click or use the arrow keys</source>
        <translation>在录制中的位置：拖动、点击或使用方向键</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="43"/>
        <location filename="../ui/PlaybackBar.cpp" line="111"/>
        <source>Frame %1 of %2 · %3</source>
        <translation>第 %1 / %2 帧 · %3</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="104"/>
        <source>Play</source>
        <translation>播放</translation>
    </message>
    <message>
        <location filename="../ui/PlaybackBar.cpp" line="118"/>
        <source>Damaged frame skipped: %1</source>
        <translation>已跳过损坏的帧：%1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::RecordControls</name>
    <message>
        <location filename="../ui/RecordControls.cpp" line="33"/>
        <source>Record</source>
        <translation>录制</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="38"/>
        <source>Record the live camera into a new folder, in the layout --record writes and playback reads (Cell → Record… chooses where)</source>
        <translation>将实时相机图像录制到新文件夹，格式与 --record 写入、回放读取的一致（单元 → 录制… 选择位置）</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="47"/>
        <source>REC 00:00 · frames: 00000 · 000.0 MiB</source>
        <translation>REC 00:00 · 帧：00000 · 000.0 MiB</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="76"/>
        <source>Not recording</source>
        <translation>未在录制</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="78"/>
        <source>Recording not started: %1</source>
        <translation>录制未开始：%1</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="85"/>
        <source>Recording into %1</source>
        <translation>正在录制到 %1</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="93"/>
        <source>Record into a new folder under</source>
        <translation>在此文件夹下新建录制文件夹</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/RecordControls.cpp" line="123"/>
        <source>%1 · frames: %n · %2</source>
        <comment>elapsed time, frames, size on disk</comment>
        <translation>
            <numerusform>%1 · 帧：%n · %2</numerusform>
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
        <translation>已录制 %1</translation>
    </message>
    <message>
        <location filename="../ui/RecordControls.cpp" line="135"/>
        <source>Stopped: %1</source>
        <translation>已停止：%1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/RecordControls.cpp" line="142"/>
        <source>Recording finished in %1 (frames: %n)</source>
        <translation>
            <numerusform>录制完成，用时 %1（帧：%n）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/RecordControls.cpp" line="144"/>
        <source>Recording stopped: %1 (frames kept: %n)</source>
        <translation>
            <numerusform>录制已停止：%1（保留帧：%n）</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>vgr::ui::SampleThumbnails</name>
    <message>
        <location filename="../ui/SampleThumbnails.cpp" line="16"/>
        <source>The kept samples; select one and press Delete to remove it</source>
        <translation>已保留的样本；选中一个并按 Delete 删除</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StepChart</name>
    <message>
        <location filename="../ui/StepChart.cpp" line="35"/>
        <source>time since step (s)</source>
        <translation>阶跃后时间 (s)</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="38"/>
        <source>mm</source>
        <translation>mm</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="46"/>
        <source>Set point (dashed) and measured response of step tests. Earlier runs stay until Clear</source>
        <translation>阶跃测试的设定值（虚线）和测得响应。之前的运行保留到“清除”为止</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="73"/>
        <source>#%1 %2 set point</source>
        <translation>#%1 %2 设定值</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="75"/>
        <source>#%1 %2 response</source>
        <translation>#%1 %2 响应</translation>
    </message>
    <message>
        <location filename="../ui/StepChart.cpp" line="87"/>
        <source>predicted (auto-tune)</source>
        <translation>预测（自整定）</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StepTestPanel</name>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="50"/>
        <source>The axis that gets the step; the other five are held</source>
        <translation>施加阶跃的轴；其余五个轴保持不动</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="54"/>
        <source>Size of the step: mm for x, y, z; degrees for roll, pitch, yaw</source>
        <translation>阶跃幅值：x、y、z 为 mm；roll、pitch、yaw 为度</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="58"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="60"/>
        <source>How long the response is recorded after the step</source>
        <translation>阶跃后记录响应的时长</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="61"/>
        <source>Run step</source>
        <translation>运行阶跃</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="62"/>
        <source>Run the step test on the connected robot</source>
        <translation>在已连接的机器人上运行阶跃测试</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="63"/>
        <source>Clear</source>
        <translation>清除</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="64"/>
        <source>Remove all runs from the chart and the table</source>
        <translation>从图表和表格中移除所有运行</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="65"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="66"/>
        <source>Save the selected run (or the last one) as CSV</source>
        <translation>将所选运行（或最后一次）保存为 CSV</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="67"/>
        <source>PNG…</source>
        <translation>PNG…</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="68"/>
        <source>Save the chart as a PNG image</source>
        <translation>将图表保存为 PNG 图像</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="69"/>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Axis</source>
        <translation>轴</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="71"/>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Step</source>
        <translation>阶跃</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="73"/>
        <source>for</source>
        <translation>时长</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Run</source>
        <translation>运行</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="87"/>
        <source>Rise (s)</source>
        <translation>上升 (s)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="88"/>
        <source>Overshoot (%)</source>
        <translation>超调 (%)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="88"/>
        <source>Settling (s)</source>
        <translation>调节 (s)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="88"/>
        <source>SS error</source>
        <translation>稳态误差</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="89"/>
        <source>IAE</source>
        <translation>IAE</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="100"/>
        <source>Metrics of completed runs: rise time 10–90 %, overshoot beyond the set point, settling into a 2 % band, steady-state error over the last 10 % of the record, integral of absolute error</source>
        <translation>已完成运行的指标：上升时间 10–90 %、超出设定值的超调、进入 2 % 误差带的调节时间、记录最后 10 % 内的稳态误差、绝对误差积分</translation>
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
        <translation>阶跃为 0 测不出任何东西：请设置幅值</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="166"/>
        <source>no rise</source>
        <translation>无上升</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="170"/>
        <source>Run %1 started %2 %3 from its set point: the robot was not at rest, so these figures include its approach. Track the target until it is centred, then run the step again.</source>
        <translation>运行 %1 开始时距设定值 %2 %3：机器人未静止，因此这些指标包含了其接近过程。请跟踪目标直至居中，然后再次运行阶跃。</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="180"/>
        <source>The response never passed 10 % and 90 % of the step</source>
        <translation>响应始终未越过阶跃的 10 % 和 90 %</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="211"/>
        <location filename="../ui/StepTestPanel.cpp" line="220"/>
        <source>No step run to export yet</source>
        <translation>尚无可导出的阶跃运行</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="226"/>
        <source>Export step run</source>
        <translation>导出阶跃运行</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="227"/>
        <source>CSV files (*.csv)</source>
        <translation>CSV 文件 (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="231"/>
        <location filename="../ui/StepTestPanel.cpp" line="241"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="236"/>
        <source>Save chart</source>
        <translation>保存图表</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="237"/>
        <source>PNG images (*.png)</source>
        <translation>PNG 图像 (*.png)</translation>
    </message>
    <message>
        <location filename="../ui/StepTestPanel.cpp" line="241"/>
        <source>Could not write %1</source>
        <translation>无法写入 %1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StereoCalibrationDialog</name>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="43"/>
        <source>Stereo calibration</source>
        <translation>双目标定</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="59"/>
        <source>Coverage</source>
        <translation>覆盖度</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="77"/>
        <source>Remove sample</source>
        <translation>删除样本</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="78"/>
        <source>Remove the selected sample (Delete)</source>
        <translation>删除所选样本（Delete）</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="79"/>
        <source>Load samples…</source>
        <translation>加载样本…</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="81"/>
        <source>Calibrate again from a folder of image pairs (left-NNNN.png, right-NNNN.png), e.g. one saved here</source>
        <translation>从图像对文件夹（left-NNNN.png、right-NNNN.png）重新标定，如此处保存的文件夹</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="83"/>
        <source>Keep intrinsics of an earlier calibration</source>
        <translation>保留先前标定的内参</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="85"/>
        <source>Keep K1, D1, K2, D2 of a calibration file; solve the right camera&apos;s pose (R, T) only</source>
        <translation>保留标定文件中的 K1、D1、K2、D2；只求解右相机的位姿（R、T）</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="87"/>
        <source>Calibrate</source>
        <translation>标定</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="89"/>
        <source>Save…</source>
        <translation>保存…</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="90"/>
        <source>Write stereo.yaml and the samples&apos; images into a folder</source>
        <translation>将 stereo.yaml 和样本图像写入文件夹</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="91"/>
        <source>Close</source>
        <translation>关闭</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="137"/>
        <source>Hold the board in view of both cameras, then move it: across the image, near and far, tilted</source>
        <translation>将标定板置于两台相机的视野中，然后移动它：横穿图像、远近变化、倾斜</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="172"/>
        <source>This camera delivers no right image: a stereo calibration needs both</source>
        <translation>此相机不提供右图像：双目标定需要两幅图像</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="192"/>
        <source>Board seen in the left image only</source>
        <translation>仅在左图像中看到标定板</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="193"/>
        <source>Board seen in the right image only</source>
        <translation>仅在右图像中看到标定板</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="194"/>
        <source>No board in view</source>
        <translation>视野中没有标定板</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="201"/>
        <source>sample %1</source>
        <translation>样本 %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="202"/>
        <source>Sample kept (in all: %n)</source>
        <translation>
            <numerusform>已保留样本（共 %n 个）</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="207"/>
        <source>Board seen, but too like a kept sample: move or tilt it</source>
        <translation>看到了标定板，但与已保留的样本太相似：请移动或倾斜它</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="219"/>
        <source>Sample removed (left: %n)</source>
        <translation>
            <numerusform>已删除样本（剩余 %n 个）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="229"/>
        <source>Calibrate from the samples (%n)</source>
        <translation>
            <numerusform>用样本标定（%n 个）</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="230"/>
        <source>Available when every bar is full, or from %n samples</source>
        <translation>
            <numerusform>当所有条都满，或样本达到 %n 个时可用</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="259"/>
        <source>Calibrating (samples: %n)…</source>
        <translation>
            <numerusform>正在标定（样本 %n 个）…</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="268"/>
        <source>Calibration failed: %1</source>
        <translation>标定失败：%1</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="273"/>
        <source>Calibrated; hold the board in view to check it live</source>
        <translation>已标定；将标定板保持在视野中可实时检查</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="281"/>
        <source>Not calibrated yet</source>
        <translation>尚未标定</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="287"/>
        <source>RMS %1 px; epipolar RMS after rectification %2 px; left fx %3 fy %4 px, right fx %5 fy %6 px; baseline %7 mm; views used: %8</source>
        <translation>RMS %1 px；校正后极线 RMS %2 px；左 fx %3 fy %4 px，右 fx %5 fy %6 px；基线 %7 mm；使用视图：%8</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="297"/>
        <source> (intrinsics kept)</source>
        <translation>（保留内参）</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="299"/>
        <source>
rejected %1: %2</source>
        <translation>
已拒绝 %1：%2</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="307"/>
        <source>Live: the board is not in view of both cameras</source>
        <translation>实时：标定板不在两台相机的视野中</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="310"/>
        <source>Live: epipolar error %1 px RMS, %2 px max</source>
        <translation>实时：极线误差 RMS %1 px，最大 %2 px</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="314"/>
        <source>; square %1 mm (board: %2 mm)</source>
        <translation>；方格 %1 mm（标定板：%2 mm）</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="326"/>
        <source>Keeping K1, D1, K2, D2 of %1</source>
        <translation>保留 %1 中的 K1、D1、K2、D2</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="335"/>
        <source>Keep the intrinsics of</source>
        <translation>保留以下文件的内参</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="336"/>
        <source>Calibration (*.yaml *.yml)</source>
        <translation>标定文件 (*.yaml *.yml)</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="347"/>
        <source>Nothing calibrated yet</source>
        <translation>尚未标定任何结果</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="349"/>
        <source>%1: cannot create the folder</source>
        <translation>%1：无法创建文件夹</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="353"/>
        <source>Saved %1 and the image pairs (%n)</source>
        <translation>
            <numerusform>已保存 %1 和图像对（%n 对）</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="360"/>
        <source>Save the calibration into</source>
        <translation>将标定保存到</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="376"/>
        <source>Loading the samples of %1…</source>
        <translation>正在加载 %1 中的样本…</translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="384"/>
        <source>Cannot load: %1</source>
        <translation>无法加载：%1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/StereoCalibrationDialog.cpp" line="395"/>
        <source>Loaded samples: %n</source>
        <translation>
            <numerusform>已加载样本：%n 个</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/StereoCalibrationDialog.cpp" line="405"/>
        <source>Load the samples of</source>
        <translation>加载以下文件夹中的样本</translation>
    </message>
</context>
<context>
    <name>vgr::ui::StereoMatcherForm</name>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="15"/>
        <source>SGBM (5 directions)</source>
        <translation>SGBM（5 个方向）</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="16"/>
        <source>SGBM HH (8 directions, full)</source>
        <translation>SGBM HH（8 个方向，完整）</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="17"/>
        <source>SGBM 3-way (3 directions)</source>
        <translation>SGBM 三路（3 个方向）</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="18"/>
        <source>Block matching (BM)</source>
        <translation>块匹配（BM）</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="20"/>
        <source>Which OpenCV matcher runs. SGBM smooths the disparity along 5 directions; HH along 8, better on slanted surfaces but several times slower and with much more memory; 3-way along 3, the fastest SGBM, a little noisier. BM compares blocks only: the fastest, with holes wherever the texture is weak.</source>
        <translation>运行哪种 OpenCV 匹配器。SGBM 沿 5 个方向平滑视差；HH 沿 8 个方向，斜面上更好，但慢数倍且占用更多内存；三路沿 3 个方向，是最快的 SGBM，噪声略多。BM 只比较图像块：最快，但纹理弱处会出现空洞。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="24"/>
        <source>Algorithm</source>
        <translation>算法</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="27"/>
        <source>Disparities</source>
        <translation>视差数</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="28"/>
        <source>How many disparities are searched from the minimum, a multiple of 16. More reaches nearer surfaces (the nearest depth is f·B / (min + this)), but the match takes proportionally longer and the leftmost columns of that width cannot be matched.</source>
        <translation>从最小值起搜索的视差数，须为 16 的倍数。越大可看到越近的表面（最近深度为 f·B / (最小值 + 此值)），但匹配耗时成比例增加，且最左侧同样宽度的列无法匹配。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="32"/>
        <source>Minimum disparity</source>
        <translation>最小视差</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="33"/>
        <source>The smallest disparity searched, in pixels: the farthest depth seen is f·B / this. Raising it drops the far background and shifts the searched range nearer.</source>
        <translation>搜索的最小视差（像素）：可见的最远深度为 f·B / 此值。调高会舍去远处背景，并把搜索范围移向近处。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="36"/>
        <source>Block size</source>
        <translation>块大小</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="37"/>
        <source>The side of the matched block, odd (SGBM 3 to 7, BM 5 to 21). Larger blocks match weak texture and give fewer holes, but blur edges and thin objects and take longer.</source>
        <translation>匹配块的边长，须为奇数（SGBM 3 到 7，BM 5 到 21）。块越大越能匹配弱纹理、空洞越少，但会模糊边缘和细小物体，且更耗时。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="40"/>
        <source>P1 (small steps)</source>
        <translation>P1（小跳变）</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="41"/>
        <source>SGBM&apos;s penalty on a 1-pixel change of disparity between neighbours; 0 takes 8·blockSize². Larger values smooth slanted and curved surfaces more.</source>
        <translation>SGBM 对相邻像素视差变化 1 像素的惩罚；0 表示取 8·块大小²。值越大，斜面和曲面越平滑。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="43"/>
        <source>P2 (large steps)</source>
        <translation>P2（大跳变）</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="44"/>
        <source>SGBM&apos;s penalty on larger jumps between neighbours, above P1; 0 takes 32·blockSize². Larger values give flatter, smoother surfaces but round off real depth edges.</source>
        <translation>SGBM 对相邻像素较大跳变的惩罚，须大于 P1；0 表示取 32·块大小²。值越大表面越平整光滑，但会磨圆真实的深度边缘。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="47"/>
        <source>Uniqueness %</source>
        <translation>唯一性 %</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="48"/>
        <source>By how many percent the best match must beat the second best (5 to 15). Higher rejects more ambiguous pixels: fewer wrong matches, more holes.</source>
        <translation>最佳匹配须比次佳匹配好多少百分比（5 到 15）。越高，剔除的歧义像素越多：错误匹配更少，空洞更多。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="50"/>
        <source>Texture threshold</source>
        <translation>纹理阈值</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="51"/>
        <source>The least texture a block needs to be matched: the sum of the horizontal gradient over the block (about 70 for a 5 px block of plain surface with 1 grey level of noise, several hundred on printed texture). Higher leaves plain surfaces unmatched instead of guessed, and holes in faint texture.</source>
        <translation>块被匹配所需的最小纹理：块内水平梯度之和（有 1 个灰度级噪声的平坦表面的 5 像素块约为 70，印刷纹理上为数百）。值越高，平坦表面越会留空而不是被猜测，弱纹理中也会出现空洞。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="55"/>
        <source>Speckle window</source>
        <translation>斑点窗口</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="56"/>
        <source>The largest patch of disparity, in pixels, removed as a speckle when it differs from its surroundings; 0 keeps every speckle. Larger removes more isolated blobs, and small real objects with them.</source>
        <translation>与周围不同时作为斑点去除的最大视差区域（像素）；0 保留所有斑点。越大去除的孤立斑块越多，小的真实物体也会随之被去除。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="59"/>
        <source>Speckle range</source>
        <translation>斑点范围</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="60"/>
        <source>How much the disparity may vary inside one connected patch, in pixels (1 or 2). Larger joins more into one patch, so fewer speckles are removed.</source>
        <translation>一个连通区域内视差允许变化的幅度（像素，1 或 2）。越大，连成一片的越多，被去除的斑点就越少。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="62"/>
        <source>Left-right check</source>
        <translation>左右一致性检查</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="63"/>
        <source>The largest difference, in pixels, between the left-to-right and the right-to-left match; -1 turns the check off. Smaller rejects more occluded and wrong pixels, leaving more holes.</source>
        <translation>左到右与右到左匹配之间允许的最大差异（像素）；-1 关闭此检查。越小，剔除的遮挡像素和错误像素越多，空洞也越多。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="66"/>
        <source>Prefilter cap</source>
        <translation>预滤波截断</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="67"/>
        <source>Where the prefiltered image (its x-derivative) is clipped, 1 to 63. Smaller makes the match less sensitive to lighting differences between the cameras and to strong edges, at the cost of detail.</source>
        <translation>预滤波图像（其 x 方向导数）的截断值，1 到 63。越小，匹配对两台相机间的光照差异和强边缘越不敏感，但会损失细节。</translation>
    </message>
    <message>
        <location filename="../ui/StereoMatcherForm.cpp" line="154"/>
        <source>%1: %2 (not applied)</source>
        <translation>%1：%2（未应用）</translation>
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
        <translation>SGBM 三路</translation>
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
        <translation>视差</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="78"/>
        <source>The matched disparity of the left image: red near, blue far, black unmatched. The white frame is the region matched at full quality around the target.</source>
        <translation>左图像的匹配视差：红色近，蓝色远，黑色未匹配。白框是目标周围以全质量匹配的区域。</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="82"/>
        <location filename="../ui/StereoTab.cpp" line="159"/>
        <source>Right image</source>
        <translation>右图像</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="101"/>
        <source>Colour scale: disparity in pixels over the searched range (depth = focal length × baseline / disparity)</source>
        <translation>色标：搜索范围内的视差（像素）（深度 = 焦距 × 基线 / 视差）</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="131"/>
        <source>Save to cell file</source>
        <translation>保存到单元文件</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="134"/>
        <source>Writes these parameters into the cell file&apos;s stereo_matcher block (the rest of the file stays as it is); the cell opens with them next time.</source>
        <translation>将这些参数写入单元文件的 stereo_matcher 块（文件其余部分保持不变）；下次打开该单元时即使用它们。</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="154"/>
        <source>This camera has no stereo matcher: its depth does not come from matching the left and right images (a ray-cast simulated camera, or a recording), so there is no disparity to show and no parameter to set. A stereo: camera, or a simulated scene with &quot;depth&quot;: &quot;matched&quot;, has them.</source>
        <translation>此相机没有立体匹配器：它的深度并非来自左右图像的匹配（光线投射的仿真相机或录制数据），因此没有可显示的视差，也没有可设置的参数。stereo: 相机或带 &quot;depth&quot;: &quot;matched&quot; 的仿真场景才有。</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="181"/>
        <source>Waiting for the first matched frame…</source>
        <translation>正在等待第一帧匹配结果…</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="238"/>
        <source>%1 % at the target</source>
        <translation>目标处 %1 %</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="239"/>
        <source>no target measured</source>
        <translation>未测到目标</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="242"/>
        <source>full frame at 1/%1 resolution %2 times a second, the target&apos;s region at full quality</source>
        <translation>全帧以 1/%1 分辨率每秒 %2 次，目标区域为全质量</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="246"/>
        <source>full frame at full quality %1 times a second</source>
        <translation>全帧以全质量每秒 %1 次</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="249"/>
        <source>Matched: %1 % of the image, %2.
Stereo step: %3 ms (remap %4, match %5, reproject %6).
Matcher: %7, %8 disparities from %9, block %10; %11.</source>
        <translation>已匹配：图像的 %1 %，%2。
立体步骤：%3 ms（重映射 %4，匹配 %5，重投影 %6）。
匹配器：%7，从 %9 起 %8 个视差，块 %10；%11。</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="266"/>
        <source>This cell was read from no cell file: choose where to save it…</source>
        <translation>此单元并非读自单元文件：请选择保存位置…</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="268"/>
        <source>Saving…</source>
        <translation>正在保存…</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="274"/>
        <source>Not saved: %1</source>
        <translation>未保存：%1</translation>
    </message>
    <message>
        <location filename="../ui/StereoTab.cpp" line="278"/>
        <source>Saved into %1</source>
        <translation>已保存到 %1</translation>
    </message>
</context>
<context>
    <name>vgr::ui::TuningPanel</name>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="30"/>
        <source>Gains of the six loops</source>
        <translation>六个回路的增益</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="36"/>
        <source>Built-in profiles; &quot;paper&quot; holds the gains of the reference paper (Kp 0.2, Ki 0.001, Kd 0.11)</source>
        <translation>内置配置；“paper”为参考论文的增益（Kp 0.2，Ki 0.001，Kd 0.11）</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="38"/>
        <source>Use</source>
        <translation>使用</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="39"/>
        <source>Load the chosen built-in profile into the running loops</source>
        <translation>将所选内置配置加载到正在运行的回路</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="40"/>
        <source>Load…</source>
        <translation>加载…</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="41"/>
        <source>Load a gain profile from a JSON file</source>
        <translation>从 JSON 文件加载增益配置</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="42"/>
        <source>Save as…</source>
        <translation>另存为…</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="43"/>
        <source>Save the gains in the table as a JSON profile (written atomically)</source>
        <translation>将表格中的增益保存为 JSON 配置（原子写入）</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="50"/>
        <source>The profile the table shows, and whether it was edited</source>
        <translation>表格显示的配置，以及是否已修改</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="54"/>
        <source>Relay auto-tune</source>
        <translation>继电器自整定</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="64"/>
        <source>Step test</source>
        <translation>阶跃测试</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="71"/>
        <source>Profile: %1 (edited)</source>
        <translation>配置：%1（已修改）</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="91"/>
        <source>Profile: %1 (auto-tuned)</source>
        <translation>配置：%1（自整定）</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="99"/>
        <source>Profile: %1, loops at %2 Hz</source>
        <translation>配置：%1，回路频率 %2 Hz</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="122"/>
        <source>Loaded %1</source>
        <translation>已加载 %1</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="133"/>
        <source>Saved %1</source>
        <translation>已保存 %1</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="142"/>
        <source>Load gain profile</source>
        <translation>加载增益配置</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="142"/>
        <location filename="../ui/TuningPanel.cpp" line="153"/>
        <source>Gain profiles (*.json)</source>
        <translation>增益配置 (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/TuningPanel.cpp" line="152"/>
        <source>Save gain profile</source>
        <translation>保存增益配置</translation>
    </message>
</context>
</TS>

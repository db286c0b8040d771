<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>Workflow</name>
    <message>
        <location filename="../ui/workflow.cpp" line="9"/>
        <source>Patient &amp;&amp; session</source>
        <translation>Patient und Sitzung</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="10"/>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="11"/>
        <source>Recording</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="12"/>
        <source>Review</source>
        <translation>Auswertung</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="13"/>
        <source>Report</source>
        <translation>Bericht</translation>
    </message>
</context>
<context>
    <name>passo::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="24"/>
        <source>Passo — gait assessment</source>
        <translation>Passo — Ganganalyse</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="43"/>
        <source>Choose or create the patient, then start a session: test protocol, sensor placement and device.</source>
        <translation>Wählen oder erstellen Sie den Patienten und beginnen Sie eine Sitzung: Testprotokoll, Sensorposition und Gerät.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="48"/>
        <source>Calibrate the sensor in the room: six accelerometer flips, a gyroscope rest and a magnetometer rotation.</source>
        <translation>Kalibrieren Sie den Sensor im Raum: sechs Lagen des Beschleunigungssensors, eine Ruhephase des Gyroskops und eine Drehung des Magnetometers.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="53"/>
        <source>Record the walk from the sensor on its serial port, with live signals and link statistics.</source>
        <translation>Zeichnen Sie den Gang über die serielle Schnittstelle des Sensors auf, mit Live-Signalen und Verbindungsstatistik.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="57"/>
        <source>Print the gait report as PDF or export the strides as CSV.</source>
        <translation>Drucken Sie den Gangbericht als PDF oder exportieren Sie die Doppelschritte als CSV.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="70"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="83"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="84"/>
        <source>&amp;Open recording…</source>
        <translation>Aufnahme ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="87"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="90"/>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="91"/>
        <source>&amp;Language…</source>
        <translation>&amp;Sprache…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="93"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="94"/>
        <source>&amp;About Passo</source>
        <translation>Ü&amp;ber Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="100"/>
        <location filename="../ui/main_window.cpp" line="101"/>
        <source>Could not open the recording</source>
        <translation>Die Aufnahme konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="106"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="111"/>
        <source>Open recording</source>
        <translation>Aufnahme öffnen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="112"/>
        <source>Passo recordings (*.csv)</source>
        <translation>Passo-Aufnahmen (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="122"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="122"/>
        <source>Language (applies at the next start):</source>
        <translation>Sprache (gilt ab dem nächsten Start):</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="129"/>
        <source>About Passo</source>
        <translation>Über Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="130"/>
        <source>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Clinical gait assessment with body-worn inertial sensors.&lt;/p&gt;&lt;p&gt;Algorithm version %2&lt;/p&gt;&lt;p&gt;Open source. The demo walk is x-io Technologies&apos; Gait-Tracking recording (MIT licence).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Klinische Ganganalyse mit am Körper getragenen Inertialsensoren.&lt;/p&gt;&lt;p&gt;Algorithmusversion %2&lt;/p&gt;&lt;p&gt;Open Source. Der Demo-Gang ist die Gait-Tracking-Aufnahme von x-io Technologies (MIT-Lizenz).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>passo::ReviewPage</name>
    <message>
        <location filename="../ui/review_page.cpp" line="20"/>
        <source>No recording open. Use File &gt; Open recording, or start Passo with --demo.</source>
        <translation>Keine Aufnahme geöffnet. Verwenden Sie Datei &gt; Aufnahme öffnen oder starten Sie Passo mit --demo.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="28"/>
        <source>Top view</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="29"/>
        <source>Side view</source>
        <translation>Seitenansicht</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="33"/>
        <source>3D path (colour: speed)</source>
        <translation>3D-Bahn (Farbe: Geschwindigkeit)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="78"/>
        <source>Angular rate</source>
        <translation>Drehrate</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="78"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="79"/>
        <source>Specific force</source>
        <translation>Spezifische Kraft</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="79"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="83"/>
        <source>&lt;b&gt;%1&lt;/b&gt; — %2 samples at %3 Hz, %4 s; %5 repeated timestamps, %6 gaps</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; — %2 Messwerte mit %3 Hz, %4 s; %5 wiederholte Zeitstempel, %6 Lücken</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="94"/>
        <source>No gait analysis: %1</source>
        <translation>Keine Ganganalyse: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="107"/>
        <source>%1 strides (%2 in the summary), %3 m; stride length %4 ± %5 m, stride time %6 ± %7 s, speed %8 m/s; end point %9 m from the start</source>
        <translation>%1 Doppelschritte (%2 in der Zusammenfassung), %3 m; Doppelschrittlänge %4 ± %5 m, Doppelschrittdauer %6 ± %7 s, Geschwindigkeit %8 m/s; Endpunkt %9 m vom Start</translation>
    </message>
</context>
<context>
    <name>passo::SignalChart</name>
    <message>
        <location filename="../ui/signal_chart.cpp" line="36"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
</context>
</TS>

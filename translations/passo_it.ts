<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT" sourcelanguage="en">
<context>
    <name>Workflow</name>
    <message>
        <location filename="../ui/workflow.cpp" line="9"/>
        <source>Patient &amp;&amp; session</source>
        <translation>Paziente e sessione</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="10"/>
        <source>Calibration</source>
        <translation>Calibrazione</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="11"/>
        <source>Recording</source>
        <translation>Registrazione</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="12"/>
        <source>Review</source>
        <translation>Revisione</translation>
    </message>
    <message>
        <location filename="../ui/workflow.cpp" line="13"/>
        <source>Report</source>
        <translation>Referto</translation>
    </message>
</context>
<context>
    <name>passo::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="24"/>
        <source>Passo — gait assessment</source>
        <translation>Passo — analisi del cammino</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="43"/>
        <source>Choose or create the patient, then start a session: test protocol, sensor placement and device.</source>
        <translation>Scegliete o create il paziente, poi avviate una sessione: protocollo di prova, posizione del sensore e dispositivo.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="48"/>
        <source>Calibrate the sensor in the room: six accelerometer flips, a gyroscope rest and a magnetometer rotation.</source>
        <translation>Calibrate il sensore nella stanza: sei ribaltamenti dell&apos;accelerometro, un riposo del giroscopio e una rotazione del magnetometro.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="53"/>
        <source>Record the walk from the sensor on its serial port, with live signals and link statistics.</source>
        <translation>Registrate il cammino dal sensore sulla sua porta seriale, con segnali in tempo reale e statistiche del collegamento.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="57"/>
        <source>Print the gait report as PDF or export the strides as CSV.</source>
        <translation>Stampate il referto del cammino in PDF o esportate i passi in CSV.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="70"/>
        <source>Ready</source>
        <translation>Pronto</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="83"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="84"/>
        <source>&amp;Open recording…</source>
        <translation>&amp;Apri registrazione…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="87"/>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="90"/>
        <source>&amp;Settings</source>
        <translation>&amp;Impostazioni</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="91"/>
        <source>&amp;Language…</source>
        <translation>&amp;Lingua…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="93"/>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="94"/>
        <source>&amp;About Passo</source>
        <translation>&amp;Informazioni su Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="100"/>
        <location filename="../ui/main_window.cpp" line="101"/>
        <source>Could not open the recording</source>
        <translation>Impossibile aprire la registrazione</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="106"/>
        <source>Opened %1</source>
        <translation>Aperto %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="111"/>
        <source>Open recording</source>
        <translation>Apri registrazione</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="112"/>
        <source>Passo recordings (*.csv)</source>
        <translation>Registrazioni Passo (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="122"/>
        <source>Language</source>
        <translation>Lingua</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="122"/>
        <source>Language (applies at the next start):</source>
        <translation>Lingua (attiva dal prossimo avvio):</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="129"/>
        <source>About Passo</source>
        <translation>Informazioni su Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="130"/>
        <source>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Clinical gait assessment with body-worn inertial sensors.&lt;/p&gt;&lt;p&gt;Algorithm version %2&lt;/p&gt;&lt;p&gt;Open source. The demo walk is x-io Technologies&apos; Gait-Tracking recording (MIT licence).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Analisi clinica del cammino con sensori inerziali indossabili.&lt;/p&gt;&lt;p&gt;Versione degli algoritmi %2&lt;/p&gt;&lt;p&gt;Open source. Il cammino dimostrativo è la registrazione Gait-Tracking di x-io Technologies (licenza MIT).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>passo::ReviewPage</name>
    <message>
        <location filename="../ui/review_page.cpp" line="20"/>
        <source>No recording open. Use File &gt; Open recording, or start Passo with --demo.</source>
        <translation>Nessuna registrazione aperta. Usate File &gt; Apri registrazione, o avviate Passo con --demo.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="28"/>
        <source>Top view</source>
        <translation>Vista dall&apos;alto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="29"/>
        <source>Side view</source>
        <translation>Vista laterale</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="33"/>
        <source>3D path (colour: speed)</source>
        <translation>Traiettoria 3D (colore: velocità)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="78"/>
        <source>Angular rate</source>
        <translation>Velocità angolare</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="78"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="79"/>
        <source>Specific force</source>
        <translation>Forza specifica</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="79"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="83"/>
        <source>&lt;b&gt;%1&lt;/b&gt; — %2 samples at %3 Hz, %4 s; %5 repeated timestamps, %6 gaps</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; — %2 campioni a %3 Hz, %4 s; %5 tempi ripetuti, %6 interruzioni</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="94"/>
        <source>No gait analysis: %1</source>
        <translation>Nessuna analisi del cammino: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="107"/>
        <source>%1 strides (%2 in the summary), %3 m; stride length %4 ± %5 m, stride time %6 ± %7 s, speed %8 m/s; end point %9 m from the start</source>
        <translation>%1 passi (%2 nel riepilogo), %3 m; lunghezza del passo %4 ± %5 m, durata del passo %6 ± %7 s, velocità %8 m/s; punto finale a %9 m dall&apos;inizio</translation>
    </message>
</context>
<context>
    <name>passo::SignalChart</name>
    <message>
        <location filename="../ui/signal_chart.cpp" line="36"/>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
</context>
</TS>

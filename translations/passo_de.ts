<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE" sourcelanguage="en">
<context>
    <name>CoreText</name>
    <message>
        <location filename="../ui/report/core_text.cpp" line="25"/>
        <source>the swings do not rotate mostly about one axis: is the sensor firmly on the foot?</source>
        <translation>die Schwungphasen drehen sich nicht überwiegend um eine Achse: sitzt der Sensor fest am Fuß?</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="28"/>
        <source>%n gap(s) over %1 s in the recording: no stride is measured across a gap; %2 m of the distance walked is their time at the walk&apos;s mean speed</source>
        <translation>
            <numerusform>%n Lücke über %1 s in der Aufnahme: über eine Lücke hinweg wird kein Doppelschritt gemessen; %2 m der Gehstrecke sind ihre Dauer bei der mittleren Gehgeschwindigkeit</numerusform>
            <numerusform>%n Lücken über %1 s in der Aufnahme: über eine Lücke hinweg wird kein Doppelschritt gemessen; %2 m der Gehstrecke sind ihre Dauer bei der mittleren Gehgeschwindigkeit</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="33"/>
        <source>%n gap(s) over %1 s in the recording: no stride is measured across a gap</source>
        <translation>
            <numerusform>%n Lücke über %1 s in der Aufnahme: über eine Lücke hinweg wird kein Doppelschritt gemessen</numerusform>
            <numerusform>%n Lücken über %1 s in der Aufnahme: über eine Lücke hinweg wird kein Doppelschritt gemessen</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="35"/>
        <source>%n short hole(s) in the recording (under %1 s: lost samples) integrated across</source>
        <translation>
            <numerusform>%n kurze Lücke in der Aufnahme (unter %1 s: verlorene Messwerte), über die hinweg integriert wurde</numerusform>
            <numerusform>%n kurze Lücken in der Aufnahme (unter %1 s: verlorene Messwerte), über die hinweg integriert wurde</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="38"/>
        <source>%n stride(s) lost samples for over %1 s: left out of the summary (their lengths are off by centimetres)</source>
        <translation>
            <numerusform>%n Doppelschritt hat über %1 s Messwerte verloren: nicht in der Zusammenfassung (seine Länge weicht um Zentimeter ab)</numerusform>
            <numerusform>%n Doppelschritte haben über %1 s Messwerte verloren: nicht in der Zusammenfassung (ihre Länge weicht um Zentimeter ab)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="43"/>
        <source>%n short hole(s) in the recording (under %1 s: lost samples) bridged</source>
        <translation>
            <numerusform>%n kurze Lücke in der Aufnahme (unter %1 s: verlorene Messwerte) überbrückt</numerusform>
            <numerusform>%n kurze Lücken in der Aufnahme (unter %1 s: verlorene Messwerte) überbrückt</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="45"/>
        <source>gap of %1 s at %2 s: walking bouts end there</source>
        <translation>Lücke von %1 s bei %2 s: dort enden die Gehabschnitte</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="47"/>
        <source>the accelerometer reads %1 g at rest, not 1 g: its calibration is off (stride lengths may be off by as much): calibrate the unit</source>
        <translation>der Beschleunigungssensor misst in Ruhe %1 g, nicht 1 g: seine Kalibrierung stimmt nicht (die Doppelschrittlängen können um ebenso viel abweichen): kalibrieren Sie die Einheit</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="52"/>
        <source>%n stride(s) with a sensor axis at its limit (saturated): left out of the summary; this walk needs a sensor with a wider range</source>
        <translation>
            <numerusform>%n Doppelschritt mit einer Sensorachse an ihrer Grenze (gesättigt): nicht in der Zusammenfassung; dieser Gang braucht einen Sensor mit größerem Messbereich</numerusform>
            <numerusform>%n Doppelschritte mit einer Sensorachse an ihrer Grenze (gesättigt): nicht in der Zusammenfassung; dieser Gang braucht einen Sensor mit größerem Messbereich</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="57"/>
        <source>no stride qualifies for the summary (all are partial, turns or low quality)</source>
        <translation>kein Doppelschritt kommt für die Zusammenfassung in Frage (alle unvollständig, Kurven oder geringe Qualität)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="60"/>
        <source>the magnetometer has no calibration (its nominal gain only, no hard- and soft-iron correction): heading from the gyro only; calibrate it (the magnetometer rotation) to have the heading from it</source>
        <translation>das Magnetometer ist nicht kalibriert (nur seine Nennverstärkung, keine Hart- und Weicheisenkorrektur): Gehrichtung nur aus dem Gyroskop; kalibrieren Sie es (die Magnetometer-Drehung), um die Gehrichtung daraus zu erhalten</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="66"/>
        <source>the magnetic field was disturbed at most stances: heading from the gyro only</source>
        <translation>das Magnetfeld war in den meisten Standphasen gestört: Gehrichtung nur aus dem Gyroskop</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="69"/>
        <source>stride length from the general constant K = 1, not validated for a shank alone (13 % long on the simulated leg): fit the patient&apos;s K on a walk of known distance, or add the thigh sensor</source>
        <translation>Doppelschrittlänge aus der allgemeinen Konstante K = 1, für den Unterschenkel allein nicht validiert (13 % zu lang am simulierten Bein): bestimmen Sie das K des Patienten an einem Gang bekannter Länge, oder fügen Sie den Oberschenkelsensor hinzu</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="74"/>
        <source>no stride length: the pendulum model needs the leg length (or the body height)</source>
        <translation>keine Doppelschrittlänge: das Pendelmodell braucht die Beinlänge (oder die Körpergröße)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="77"/>
        <source>the sensor stands still for %1 % of each gait cycle, as a foot does through its foot-flat, where a shank turns through its stance: is the sensor on the foot (analyse it as foot_%2)?</source>
        <translation>der Sensor steht %1 % jedes Gangzyklus still, wie ein Fuß mit voller Sohle am Boden, wo sich ein Unterschenkel durch seine Standphase dreht: ist der Sensor am Fuß (analysieren Sie ihn als foot_%2)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="82"/>
        <source>the sensor stands still for %1 % of each gait cycle, as a foot does through its foot-flat, where a thigh turns through its stance: is the sensor on the foot (analyse it as foot_%2)?</source>
        <translation>der Sensor steht %1 % jedes Gangzyklus still, wie ein Fuß mit voller Sohle am Boden, wo sich ein Oberschenkel durch seine Standphase dreht: ist der Sensor am Fuß (analysieren Sie ihn als foot_%2)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="87"/>
        <source>no stride length: the inverted pendulum needs the sensor&apos;s height (leg length)</source>
        <translation>keine Doppelschrittlänge: das inverse Pendel braucht die Höhe des Sensors (Beinlänge)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="90"/>
        <source>no stride length: the peak-to-peak model needs the person&apos;s constant K</source>
        <translation>keine Doppelschrittlänge: das Spitze-Spitze-Modell braucht die Konstante K der Person</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="92"/>
        <source>%1:%2: the last line is incomplete (file cut off?) and was ignored</source>
        <translation>%1:%2: die letzte Zeile ist unvollständig (Datei abgeschnitten?) und wurde ignoriert</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="94"/>
        <source>%n sample(s) of &apos;%1&apos; with empty or NaN cells left out (lost samples: holes in the timing)</source>
        <translation>
            <numerusform>%n Messwert von &apos;%1&apos; mit leeren oder NaN-Zellen ausgelassen (verlorene Messwerte: Lücken in der Zeitbasis)</numerusform>
            <numerusform>%n Messwerte von &apos;%1&apos; mit leeren oder NaN-Zellen ausgelassen (verlorene Messwerte: Lücken in der Zeitbasis)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="100"/>
        <source>the gyroscope reads up to %1 deg/s, beyond what any gyroscope measures (4000 deg/s): are its units right (deg/s written as rad/s)?</source>
        <translation>das Gyroskop misst bis zu %1 deg/s, mehr als jedes Gyroskop misst (4000 deg/s): stimmen seine Einheiten (deg/s als rad/s geschrieben)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="105"/>
        <source>the header declares %1 Hz but the timestamps are %2 s apart (%3 Hz): is time_s in milliseconds or microseconds?</source>
        <translation>der Kopf gibt %1 Hz an, aber die Zeitstempel liegen %2 s auseinander (%3 Hz): ist time_s in Millisekunden oder Mikrosekunden?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="110"/>
        <source>the header declares %1 Hz but the timestamps are %2 s apart (%3 Hz): is the header&apos;s sample rate right?</source>
        <translation>der Kopf gibt %1 Hz an, aber die Zeitstempel liegen %2 s auseinander (%3 Hz): stimmt die Abtastrate im Kopf?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="116"/>
        <source>the samples are %1 s apart (%2 Hz): gait analysis needs 10 Hz at least (is time_s in milliseconds or microseconds?)</source>
        <translation>die Messwerte liegen %1 s auseinander (%2 Hz): die Ganganalyse braucht mindestens 10 Hz (ist time_s in Millisekunden oder Mikrosekunden?)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="121"/>
        <source>the recording is too short to analyse: %1 s (at least %2 s)</source>
        <translation>die Aufnahme ist zu kurz für eine Analyse: %1 s (mindestens %2 s)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="123"/>
        <source>too short to analyse: %1 s (at least 3 s of walking)</source>
        <translation>zu kurz für eine Analyse: %1 s (mindestens 3 s Gehen)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="125"/>
        <source>no walking found: the foot never left the ground (only standing?)</source>
        <translation>kein Gehen gefunden: der Fuß hat den Boden nie verlassen (nur Stehen?)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="127"/>
        <source>no walking found: the foot never left the ground, and the gyroscope never turns faster than %1 deg/s while the accelerometer shows movement: are its units right (rad/s written as deg/s)?</source>
        <translation>kein Gehen gefunden: der Fuß hat den Boden nie verlassen, und das Gyroskop dreht nie schneller als %1 deg/s, während der Beschleunigungssensor Bewegung zeigt: stimmen seine Einheiten (rad/s als deg/s geschrieben)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="132"/>
        <source>the sensor stands still for only %1 % of each gait cycle, where a foot stands still through its foot-flat (20-30 %): is the sensor on the thigh or the shank (analyse it with that placement), or has this gait no foot-flat to measure strides from?</source>
        <translation>der Sensor steht nur %1 % jedes Gangzyklus still, wo ein Fuß mit voller Sohle am Boden stillsteht (20-30 %): ist der Sensor am Ober- oder Unterschenkel (analysieren Sie ihn mit dieser Position), oder hat dieser Gang keine Phase mit voller Sohle, aus der sich Doppelschritte messen lassen?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="139"/>
        <source>no valid stride: a sensor axis was at its limit (saturated) in %1 of %2 swings, so they cannot be tracked: this walk needs a sensor with a wider range</source>
        <translation>kein gültiger Doppelschritt: eine Sensorachse war in %1 von %2 Schwungphasen an ihrer Grenze (gesättigt), die sich daher nicht verfolgen lassen: dieser Gang braucht einen Sensor mit größerem Messbereich</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="144"/>
        <source>no valid stride found in %1 stance-to-stance movements: is the sensor on a foot, and did the patient walk?</source>
        <translation>kein gültiger Doppelschritt in %1 Bewegungen von Standphase zu Standphase gefunden: ist der Sensor an einem Fuß, und ist der Patient gegangen?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="149"/>
        <source>no valid stride found in %1 stance-to-stance movements, and the gyroscope never turns faster than %2 deg/s while the accelerometer shows movement: are its units right (rad/s written as deg/s)?</source>
        <translation>kein gültiger Doppelschritt in %1 Bewegungen von Standphase zu Standphase gefunden, und das Gyroskop dreht nie schneller als %2 deg/s, während der Beschleunigungssensor Bewegung zeigt: stimmen seine Einheiten (rad/s als deg/s geschrieben)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="155"/>
        <source>no valid stride found in %1 stance-to-stance movements: the gyroscope&apos;s axes do not seem to be the accelerometer&apos;s: read as %2, the movements come to rest at the next stance (%3 m/s left, %4 m/s as recorded): check how the device or its export maps the gyroscope&apos;s axes</source>
        <translation>kein gültiger Doppelschritt in %1 Bewegungen von Standphase zu Standphase gefunden: die Achsen des Gyroskops scheinen nicht die des Beschleunigungssensors zu sein: gelesen als %2 kommen die Bewegungen in der nächsten Standphase zur Ruhe (%3 m/s übrig, %4 m/s wie aufgezeichnet): prüfen Sie, wie das Gerät oder sein Export die Achsen des Gyroskops zuordnet</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="161"/>
        <source>the movements between the still moments do not rotate about one axis as a foot&apos;s swings do (%1 % about the main axis): is the sensor on a foot?</source>
        <translation>die Bewegungen zwischen den Ruhemomenten drehen sich nicht um eine Achse wie die Schwungphasen eines Fußes (%1 % um die Hauptachse): ist der Sensor an einem Fuß?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="166"/>
        <source>the foot never stands still: the gyroscope never reads under %1 deg/s, where a sensor at rest reads about 0: are the columns right (the accelerometer&apos;s in the gyroscope&apos;s?), or its bias?</source>
        <translation>der Fuß steht nie still: das Gyroskop misst nie unter %1 deg/s, wo ein ruhender Sensor etwa 0 misst: stimmen die Spalten (die des Beschleunigungssensors in denen des Gyroskops?), oder sein Offset?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="171"/>
        <source>the foot never stands still: no zero-velocity period (is the sensor on a foot?)</source>
        <translation>der Fuß steht nie still: keine Phase ohne Geschwindigkeit (ist der Sensor an einem Fuß?)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="174"/>
        <source>the accelerometer reads %1 g (%2 m/s^2) while the gyroscope shows the sensor at rest, where it must read 1 g: are the recording&apos;s units or its calibration right?</source>
        <translation>der Beschleunigungssensor misst %1 g (%2 m/s^2), während das Gyroskop den Sensor in Ruhe zeigt, wo er 1 g messen muss: stimmen die Einheiten der Aufnahme oder ihre Kalibrierung?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="179"/>
        <source>does not move like a lower back: its angular rate reaches %1 deg/s (99th percentile; a trunk turns below %2 deg/s): is the sensor on a foot or a leg?</source>
        <translation>bewegt sich nicht wie ein unterer Rücken: seine Winkelgeschwindigkeit erreicht %1 deg/s (99. Perzentil; ein Rumpf dreht sich unter %2 deg/s): ist der Sensor an einem Fuß oder einem Bein?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="184"/>
        <source>no walking found: no %1 steps in a row (a lower-back sensor shows a loading peak at each heel strike)</source>
        <translation>kein Gehen gefunden: keine %1 Schritte in Folge (ein Sensor am unteren Rücken zeigt bei jedem Fersenkontakt eine Belastungsspitze)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="189"/>
        <source>does not move like a shank: %1 % of its rotation is about the vertical, as a trunk turns (a leg swings about a horizontal axis): is the sensor on the lower back?</source>
        <translation>bewegt sich nicht wie ein Unterschenkel: %1 % seiner Drehung ist um die Vertikale, wie ein Rumpf sich dreht (ein Bein schwingt um eine horizontale Achse): ist der Sensor am unteren Rücken?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="195"/>
        <source>does not move like a thigh: %1 % of its rotation is about the vertical, as a trunk turns (a leg swings about a horizontal axis): is the sensor on the lower back?</source>
        <translation>bewegt sich nicht wie ein Oberschenkel: %1 % seiner Drehung ist um die Vertikale, wie ein Rumpf sich dreht (ein Bein schwingt um eine horizontale Achse): ist der Sensor am unteren Rücken?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="201"/>
        <source>does not move like a shank: only %1 % of its rotation is about one axis (a leg&apos;s swing is): is the sensor on the leg?</source>
        <translation>bewegt sich nicht wie ein Unterschenkel: nur %1 % seiner Drehung ist um eine Achse (wie der Schwung eines Beins): ist der Sensor am Bein?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="206"/>
        <source>does not move like a thigh: only %1 % of its rotation is about one axis (a leg&apos;s swing is): is the sensor on the leg?</source>
        <translation>bewegt sich nicht wie ein Oberschenkel: nur %1 % seiner Drehung ist um eine Achse (wie der Schwung eines Beins): ist der Sensor am Bein?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="211"/>
        <source>no walking found: fewer than three swings in a row (a sensor on the shank shows one fast sagittal rotation at each swing)</source>
        <translation>kein Gehen gefunden: weniger als drei Schwungphasen in Folge (ein Sensor am Unterschenkel zeigt bei jedem Schwung eine schnelle sagittale Drehung)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="216"/>
        <source>no walking found: fewer than three swings in a row (a sensor on the thigh shows one fast sagittal rotation at each swing)</source>
        <translation>kein Gehen gefunden: weniger als drei Schwungphasen in Folge (ein Sensor am Oberschenkel zeigt bei jedem Schwung eine schnelle sagittale Drehung)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="222"/>
        <source>the pose at %1 s does not fit the calibration (|f| - g = %2 m/s^2): was the sensor still?</source>
        <translation>die Lage bei %1 s passt nicht zur Kalibrierung (|f| - g = %2 m/s^2): lag der Sensor still?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="226"/>
        <source>the gyro bias changed by %1 deg/s during the session: let the sensor warm up and calibrate again</source>
        <translation>der Nullpunkt des Gyroskops änderte sich während der Sitzung um %1 deg/s: lassen Sie den Sensor warm werden und kalibrieren Sie erneut</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="231"/>
        <source>turns were found about some axes only: gain left at the nominal value</source>
        <translation>Drehungen nur um einige Achsen gefunden: Verstärkung auf dem Nennwert belassen</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="233"/>
        <source>the magnetometer could not be aligned with the accelerometer (too few slow moments): headings may be off by the axes&apos; misalignment</source>
        <translation>das Magnetometer konnte nicht am Beschleunigungssensor ausgerichtet werden (zu wenige langsame Momente): die Richtungen können um die Fehlausrichtung der Achsen abweichen</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="238"/>
        <source>%n sample(s) were rejected as disturbed (most between %1 and %2 s): calibrate away from metal and electronics</source>
        <translation>
            <numerusform>%n Messwert wurde als gestört verworfen (meist zwischen %1 und %2 s): kalibrieren Sie entfernt von Metall und Elektronik</numerusform>
            <numerusform>%n Messwerte wurden als gestört verworfen (meist zwischen %1 und %2 s): kalibrieren Sie entfernt von Metall und Elektronik</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="243"/>
        <source>not enough static poses: no pose with the %1 axis along gravity, and fewer than %2 distinct poses for a free-hand calibration (looked at %3 s, found %4 static poses of at least %5 s)</source>
        <translation>zu wenige ruhende Lagen: keine Lage mit der Achse %1 entlang der Schwerkraft, und weniger als %2 verschiedene Lagen für eine Kalibrierung aus freier Hand (%3 s betrachtet, %4 ruhende Lagen von mindestens %5 s gefunden)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="248"/>
        <source>free-hand calibration needs at least 9 static poses, found %1</source>
        <translation>die Kalibrierung aus freier Hand braucht mindestens 9 ruhende Lagen, gefunden %1</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="250"/>
        <source>the gyro was never still long enough: %1 s of rest found in %2 s, at least %3 s needed</source>
        <translation>das Gyroskop lag nie lange genug still: %1 s Ruhe in %2 s gefunden, mindestens %3 s nötig</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="254"/>
        <source>the session has no magnetometer columns (mag_x, mag_y, mag_z)</source>
        <translation>die Sitzung hat keine Magnetometer-Spalten (mag_x, mag_y, mag_z)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="256"/>
        <source>too few magnetometer samples for a calibration: %1, at least %2 needed</source>
        <translation>zu wenige Magnetometer-Messwerte für eine Kalibrierung: %1, mindestens %2 nötig</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="258"/>
        <source>the rotation covered only %1 % of the sphere (at least %2 % needed, %3 samples over %4 s): turn the sensor through every orientation and calibrate again</source>
        <translation>die Drehung deckte nur %1 % der Kugel ab (mindestens %2 % nötig, %3 Messwerte über %4 s): drehen Sie den Sensor in jede Richtung und kalibrieren Sie erneut</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="264"/>
        <source>the rotation stayed mostly in one plane (%1 s looked at): tilt the sensor through every orientation, not only about one axis</source>
        <translation>die Drehung blieb meist in einer Ebene (%1 s betrachtet): kippen Sie den Sensor in jede Richtung, nicht nur um eine Achse</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="269"/>
        <source>the magnetometer never changed: no rotation in the session</source>
        <translation>das Magnetometer änderte sich nie: keine Drehung in der Sitzung</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="271"/>
        <source>the magnetometer samples do not lie on an ellipsoid</source>
        <translation>die Magnetometer-Messwerte liegen nicht auf einem Ellipsoid</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="273"/>
        <source>the moves between the poses do not turn the sensor about every axis (turn it over different edges between the poses)</source>
        <translation>die Bewegungen zwischen den Lagen drehen den Sensor nicht um jede Achse (kippen Sie ihn zwischen den Lagen über verschiedene Kanten)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="278"/>
        <source>the gyro&apos;s turns and the accelerometer&apos;s gravity disagree by %1 deg RMS over the %2 moves between the poses (at most %3): a pose not still, or an accelerometer calibrated from too few poses</source>
        <translation>die Drehungen des Gyroskops und die Schwerkraft des Beschleunigungssensors weichen um %1 deg RMS über die %2 Bewegungen zwischen den Lagen ab (höchstens %3): eine Lage nicht ruhig, oder ein Beschleunigungssensor aus zu wenigen Lagen kalibriert</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="284"/>
        <source>%1 moves between still poses turned the sensor by 20 deg or more; %2 are needed (six faces alone give five: add the edges)</source>
        <translation>%1 Bewegungen zwischen ruhenden Lagen drehten den Sensor um 20 deg oder mehr; %2 sind nötig (die sechs Flächen allein ergeben fünf: fügen Sie die Kanten hinzu)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="290"/>
        <source>sagittal angular rate: mid-swing peaks, contacts at the minima around them (Aminian et al. 2002; Salarian et al. 2004)</source>
        <translation>sagittale Winkelgeschwindigkeit: Spitzen in der Mitte der Schwungphase, Kontakte an den Minima um sie herum (Aminian et al. 2002; Salarian et al. 2004)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="295"/>
        <source>vertical acceleration loading peaks (Zijlstra and Hof 2003; McCamley et al. 2012), turning the lateral weight transfers (Hof et al. 2005)</source>
        <translation>Belastungsspitzen der vertikalen Beschleunigung (Zijlstra und Hof 2003; McCamley et al. 2012), in Drehungen die seitlichen Gewichtsverlagerungen (Hof et al. 2005)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="299"/>
        <source>sagittal angular rate (rad/s)</source>
        <translation>sagittale Winkelgeschwindigkeit (rad/s)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="300"/>
        <source>vertical acceleration (m/s^2)</source>
        <translation>vertikale Beschleunigung (m/s^2)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="302"/>
        <source>thigh pendulum (Miyazaki 1997), L = %1 m, K = %2</source>
        <translation>Oberschenkelpendel (Miyazaki 1997), L = %1 m, K = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="304"/>
        <source>leg pendulum over stance from the shank&apos;s excursion, L = %1 m, K = %2</source>
        <translation>Beinpendel über die Standphase aus der Auslenkung des Unterschenkels, L = %1 m, K = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="306"/>
        <source>thigh and shank double segment (Aminian et al. 2002), thigh %1 m, shank %2 m, K = %3</source>
        <translation>Doppelsegment Ober- und Unterschenkel (Aminian et al. 2002), Oberschenkel %1 m, Unterschenkel %2 m, K = %3</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="310"/>
        <source>inverted pendulum (Zijlstra and Hof 2003), l = %1 m, K = %2</source>
        <translation>inverses Pendel (Zijlstra und Hof 2003), l = %1 m, K = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="312"/>
        <source>peak-to-peak vertical acceleration (Fang et al. 2005), K = %1</source>
        <translation>Spitze-Spitze der vertikalen Beschleunigung (Fang et al. 2005), K = %1</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="314"/>
        <source>personal speed regression L = %1 V + %2 m (the seed&apos;s walking-speed calibration), from each stride&apos;s time</source>
        <translation>persönliche Geschwindigkeitsregression L = %1 V + %2 m (die Gehgeschwindigkeits-Kalibrierung der Vorlesung), aus der Dauer jedes Doppelschritts</translation>
    </message>
</context>
<context>
    <name>ReportLabels</name>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="12"/>
        <source>right foot</source>
        <translation>rechter Fuß</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="13"/>
        <source>left foot</source>
        <translation>linker Fuß</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="14"/>
        <source>right shank</source>
        <translation>rechter Unterschenkel</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="15"/>
        <source>left shank</source>
        <translation>linker Unterschenkel</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="16"/>
        <source>right thigh</source>
        <translation>rechter Oberschenkel</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="17"/>
        <source>left thigh</source>
        <translation>linker Oberschenkel</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="18"/>
        <source>lower back</source>
        <translation>unterer Rücken</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="23"/>
        <source>10 m walk</source>
        <translation>10-m-Gehtest</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="24"/>
        <source>2-minute walk</source>
        <translation>2-Minuten-Gehtest</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="25"/>
        <source>6-minute walk</source>
        <translation>6-Minuten-Gehtest</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="26"/>
        <source>Timed Up and Go</source>
        <translation>Timed Up and Go</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="27"/>
        <source>free walk</source>
        <translation>freies Gehen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="28"/>
        <source>treadmill</source>
        <translation>Laufband</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="33"/>
        <source>Stride</source>
        <translation>Doppel­schritt</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="34"/>
        <source>Heel strike</source>
        <translation>Fersen­auf­satz</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="35"/>
        <source>Toe-off</source>
        <translation>Zehen­ab­lösung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="36"/>
        <location filename="../ui/report/report_labels.cpp" line="37"/>
        <source>Stride length</source>
        <translation>Doppel­schritt­länge</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="38"/>
        <location filename="../ui/report/report_labels.cpp" line="39"/>
        <source>Stride time</source>
        <translation>Doppel­schritt­zeit</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="40"/>
        <source>Speed</source>
        <translation>Geschwin­dig­keit</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="41"/>
        <source>Stance</source>
        <translation>Stand­phase</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="42"/>
        <source>Swing</source>
        <translation>Schwung­phase</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="43"/>
        <source>Step time</source>
        <translation>Schrittzeit</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="44"/>
        <source>Double support</source>
        <translation>Doppel­stand­phase</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="45"/>
        <source>Clearance</source>
        <translation>Boden­frei­heit</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="46"/>
        <source>Strike angle</source>
        <translation>Auf­satz­winkel</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="47"/>
        <source>Toe-off angle</source>
        <translation>Ab­stoß­winkel</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="48"/>
        <source>Incline</source>
        <translation>Steigung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="49"/>
        <source>Turn</source>
        <translation>Drehung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="50"/>
        <location filename="../ui/report/report_labels.cpp" line="52"/>
        <source>Cadence</source>
        <translation>Kadenz</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="51"/>
        <source>Distance walked</source>
        <translation>Gehstrecke</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="53"/>
        <source>Walking time</source>
        <translation>Gehzeit</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="54"/>
        <source>Side</source>
        <translation>Seite</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="59"/>
        <source>strides/min</source>
        <translation>Doppelschritte/min</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="60"/>
        <source>steps/min</source>
        <translation>Schritte/min</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="71"/>
        <source>partial</source>
        <translation>unvollständig</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="72"/>
        <source>turn</source>
        <translation>Kurve</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="73"/>
        <source>saturated</source>
        <translation>gesättigt</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="74"/>
        <source>low quality</source>
        <translation>geringe Qualität</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="75"/>
        <source>backward</source>
        <translation>rückwärts</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="76"/>
        <source>excluded</source>
        <translation>ausgeschlossen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="81"/>
        <source>Initial contact (s)</source>
        <translation>Initialkontakt (s)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="82"/>
        <source>Final contact (s)</source>
        <translation>Endkontakt (s)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="92"/>
        <source>not measured: %1</source>
        <translation>nicht gemessen: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="96"/>
        <source>%1 s, from the first way-point to the last (%2 way-points; %3 m walked)</source>
        <translation>%1 s, vom ersten bis zum letzten Wegpunkt (%2 Wegpunkte; %3 m gegangen)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="100"/>
        <source>%1 s, from the first way-point to the last (%2 way-points)</source>
        <translation>%1 s, vom ersten bis zum letzten Wegpunkt (%2 Wegpunkte)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="104"/>
        <source>; phases %1 s</source>
        <translation>; Phasen %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="110"/>
        <source>%1 m/s, speed over the middle 10 m (10 m in %2 s; %3 m walked)</source>
        <translation>%1 m/s, Geschwindigkeit auf den mittleren 10 m (10 m in %2 s; %3 m gegangen)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="115"/>
        <source>%1 m, distance in %2 minutes (from the recording&apos;s start; %3 m/s on average)</source>
        <translation>%1 m, Strecke in %2 Minuten (ab Beginn der Aufnahme; im Mittel %3 m/s)</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/report_labels.cpp" line="124"/>
        <source>%n turn(s) of %1° or more, %2° in %3 s on average</source>
        <translation>
            <numerusform>%n Drehung von %1° oder mehr, im Mittel %2° in %3 s</numerusform>
            <numerusform>%n Drehungen von %1° oder mehr, im Mittel %2° in %3 s</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="134"/>
        <source>rise %1 s</source>
        <translation>Aufstehen %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="135"/>
        <source>walk out %1 s</source>
        <translation>Hinweg %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="136"/>
        <source>turn %1 s (%2°)</source>
        <translation>Wende %1 s (%2°)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="137"/>
        <source>walk back %1 s</source>
        <translation>Rückweg %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="138"/>
        <source>turn and sit %1 s</source>
        <translation>Drehen und Hinsetzen %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="147"/>
        <source>%1 %2 / %3 %4 (SI %5 %)</source>
        <translation>%1 %2 / %3 %4 (SI %5 %)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="155"/>
        <source>nominal gains of the recording (no calibration file)</source>
        <translation>Nennverstärkungen der Aufnahme (keine Kalibrierdatei)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="159"/>
        <source>the workspace&apos;s calibration of %1 (%2)</source>
        <translation>die im Arbeitsbereich gespeicherte Kalibrierung von %1 (%2)</translation>
    </message>
</context>
<context>
    <name>ReportPainter</name>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Parameter</source>
        <translation>Parameter</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>SD</source>
        <translation>SA</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>CV %</source>
        <translation>VK %</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Normal range ¹</source>
        <translation>Normbereich ¹</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Strides</source>
        <translation>Doppelschritte</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="114"/>
        <source>within</source>
        <translation>innerhalb</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="115"/>
        <source>outside</source>
        <translation>außerhalb</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="126"/>
        <source>Normal range: mean ± 1 SD of healthy adults of this age decade and sex, comfortable speed (%1).</source>
        <translation>Normbereich: Mittelwert ± 1 SA gesunder Erwachsener dieses Altersjahrzehnts und Geschlechts, bequeme Geschwindigkeit (%1).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="129"/>
        <source>No normative band: age and sex not given.</source>
        <translation>Kein Normbereich: Alter und Geschlecht nicht angegeben.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Left / right</source>
        <translation>Links / rechts</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Left</source>
        <translation>Links</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Right</source>
        <translation>Rechts</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Symmetry index (%)</source>
        <translation>Symmetrieindex (%)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="169"/>
        <source>Passo %1, algorithm %2 — %3</source>
        <translation>Passo %1, Algorithmus %2 — %3</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="172"/>
        <source>no patient</source>
        <translation>kein Patient</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="174"/>
        <source>Page %1 of %2</source>
        <translation>Seite %1 von %2</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="180"/>
        <source>%1 samples at %2 Hz, %3 s</source>
        <translation>%1 Abtastwerte bei %2 Hz, %3 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="182"/>
        <source>Gait assessment report</source>
        <translation>Befund der Ganganalyse</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="185"/>
        <source>female</source>
        <translation>weiblich</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="185"/>
        <source>male</source>
        <translation>männlich</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="186"/>
        <source>%1 years</source>
        <translation>%1 Jahre</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="186"/>
        <location filename="../ui/report/report_painter.cpp" line="188"/>
        <location filename="../ui/report/report_painter.cpp" line="190"/>
        <source>not given</source>
        <translation>nicht angegeben</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="188"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="189"/>
        <source>Age, sex</source>
        <translation>Alter, Geschlecht</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="190"/>
        <source>Session</source>
        <translation>Sitzung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="191"/>
        <source>Test protocol</source>
        <translation>Testprotokoll</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="192"/>
        <source>free walk</source>
        <translation>freies Gehen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="193"/>
        <source>Test result</source>
        <translation>Testergebnis</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="193"/>
        <source>none for this protocol</source>
        <translation>keines für dieses Protokoll</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="195"/>
        <source>Sensor placement</source>
        <translation>Sensorposition</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="195"/>
        <source>right foot (assumed: the recording does not say)</source>
        <translation>rechter Fuß (angenommen: die Aufnahme sagt es nicht)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="197"/>
        <source>Recording</source>
        <translation>Aufnahme</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="204"/>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="205"/>
        <source>Clinician</source>
        <translation>Untersucher</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="282"/>
        <source>Reviewed by: %1, ____________________</source>
        <translation>Geprüft von: %1, ____________________</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="353"/>
        <source>The patient&apos;s visits</source>
        <translation>Die Besuche des Patienten</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="356"/>
        <source>Each visit&apos;s analysis as stored in the workspace (as the clinician left it); this report&apos;s in bold. SI: the left / right symmetry index (Robinson et al. 1987), where both feet or the lower back&apos;s steps by side were measured.</source>
        <translation>Die Analyse jedes Besuchs, wie sie im Arbeitsbereich gespeichert ist (wie der Kliniker sie hinterlassen hat); die dieses Berichts fett. SI: der Symmetrieindex links / rechts (Robinson et al. 1987), wo beide Füße oder die Schritte des unteren Rückens nach Seite gemessen wurden.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="362"/>
        <source>This report&apos;s walk is not one of the workspace&apos;s sessions: it is stored nowhere.</source>
        <translation>Der Gang dieses Befunds ist keine Sitzung des Arbeitsbereichs: er ist nirgends gespeichert.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="364"/>
        <source>The latest %1 of %2 visits.</source>
        <translation>Die letzten %1 von %2 Besuchen.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="371"/>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="372"/>
        <source>Protocol</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="375"/>
        <source>%1 SI (%)</source>
        <translation>%1 SI (%)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="403"/>
        <source>Speed and stride length over the visits</source>
        <translation>Geschwindigkeit und Doppelschrittlänge über die Besuche</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="409"/>
        <source>Days since the first of these visits (%1)</source>
        <translation>Tage seit dem ersten dieser Besuche (%1)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="410"/>
        <source>m/s, m</source>
        <translation>m/s, m</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="201"/>
        <source>Other foot</source>
        <translation>Anderer Fuß</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="153"/>
        <source>Symmetry index (Robinson et al. 1987): (left - right) / mean of the two x 100 %; 0 is symmetric, positive where the left is the larger.</source>
        <translation>Symmetrieindex (Robinson et al. 1987): (links - rechts) / Mittel der beiden x 100 %; 0 ist symmetrisch, positiv, wo links größer ist.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="202"/>
        <source>%1 — in the left / right comparison under the summary</source>
        <translation>%1 — im Links-rechts-Vergleich unter der Zusammenfassung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="220"/>
        <source>No warnings.</source>
        <translation>Keine Warnungen.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/report_painter.cpp" line="226"/>
        <source>… and %n more warning(s): Review and the analysis JSON (passo-cli analyze --json) list them all.</source>
        <translation>
            <numerusform>… und %n weitere Warnung: die Auswertung und das Analyse-JSON (passo-cli analyze --json) führen alle auf.</numerusform>
            <numerusform>… und %n weitere Warnungen: die Auswertung und das Analyse-JSON (passo-cli analyze --json) führen alle auf.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="231"/>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="251"/>
        <source>%1: on page 2.</source>
        <translation>%1: auf Seite 2.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="275"/>
        <source>Clinical interpretation</source>
        <translation>Klinische Beurteilung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="281"/>
        <source>Reviewed by: ____________________</source>
        <translation>Geprüft von: ____________________</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="286"/>
        <source>Date: ______________</source>
        <translation>Datum: ______________</translation>
    </message>
</context>
<context>
    <name>ReportWriter</name>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="89"/>
        <source>Foot-mounted inertial sensor, zero-velocity-aided navigation</source>
        <translation>Inertialsensor am Fuß, Navigation mit Nullgeschwindigkeits-Stützung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="91"/>
        <source>Summary</source>
        <translation>Zusammenfassung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="116"/>
        <source>Strides, flags and warnings</source>
        <translation>Doppelschritte, Markierungen und Warnungen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="94"/>
        <source>Strides in the summary: those with no flag. Variability (CV) only from %1 strides. Cadence in strides (one foot) per minute.</source>
        <translation>In der Zusammenfassung: Doppelschritte ohne Markierung. Variabilität (VK) erst ab %1 Doppelschritten. Kadenz in Doppelschritten (ein Fuß) pro Minute.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="99"/>
        <source>The strides, plots and path of this report are the %1&apos;s.</source>
        <translation>Die Doppelschritte, Diagramme und der Pfad dieses Berichts sind die des %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="100"/>
        <location filename="../ui/report/report_pdf.cpp" line="202"/>
        <source>left foot</source>
        <translation>linken Fußes</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="100"/>
        <location filename="../ui/report/report_pdf.cpp" line="202"/>
        <source>right foot</source>
        <translation>rechten Fußes</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="103"/>
        <source>Step time: from the other foot&apos;s heel strike to this foot&apos;s. Double support: both feet on the ground, from this foot&apos;s heel strike to the other&apos;s toe-off and from the other&apos;s heel strike to this foot&apos;s toe-off, in % of this foot&apos;s gait cycle (Perry 1992); from both recordings on one clock.</source>
        <translation>Schrittzeit: vom Fersenaufsatz des anderen Fußes bis zu dem dieses Fußes. Doppelstandphase: beide Füße am Boden, vom Fersenaufsatz dieses Fußes bis zur Zehenablösung des anderen und vom Fersenaufsatz des anderen bis zur Zehenablösung dieses Fußes, in % seines Gangzyklus (Perry 1992); aus beiden Aufzeichnungen auf einer Uhr.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="109"/>
        <source>No step time or double support: on one clock the two feet do not keep one rhythm (their strides do not alternate).</source>
        <translation>Keine Schrittzeit, keine Doppelstandphase: auf einer gemeinsamen Uhr halten die beiden Füße keinen gemeinsamen Rhythmus (ihre Doppelschritte wechseln sich nicht ab).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="133"/>
        <source>%1 strides found, %2 in the summary. Flagged: %3 partial (gait initiation or termination), %4 turns, %5 saturated, %6 low quality, %7 excluded by the clinician.</source>
        <translation>%1 Doppelschritte gefunden, %2 in der Zusammenfassung. Markiert: %3 unvollständig (Gangbeginn oder -ende), %4 Kurven, %5 gesättigt, %6 geringe Qualität, %7 vom Untersucher ausgeschlossen.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="142"/>
        <source>%1 steps back (walked backwards).</source>
        <translation>%1 Schritte zurück (rückwärts gegangen).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="149"/>
        <source>Gait phases: foot pitch rate, stance shaded</source>
        <translation>Gangphasen: Nickrate des Fußes, Standphase schattiert</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="150"/>
        <location filename="../ui/report/report_pdf.cpp" line="204"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="151"/>
        <location filename="../ui/report/report_pdf.cpp" line="239"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="181"/>
        <source>%1, mean ± SD of %2 cycles</source>
        <translation>%1, Mittelwert ± SA von %2 Zyklen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="182"/>
        <source>Gait cycle (%), heel strike to heel strike</source>
        <translation>Gangzyklus (%), Fersenaufsatz bis Fersenaufsatz</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="194"/>
        <source>toe-off</source>
        <translation>Zehenablösung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="201"/>
        <source>Stride length and speed, both feet (the %1&apos;s as triangles)</source>
        <translation>Doppelschrittlänge und Geschwindigkeit, beide Füße (die des %1 als Dreiecke)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="203"/>
        <source>Stride length and speed over the walk (strides in the summary)</source>
        <translation>Doppelschrittlänge und Geschwindigkeit im Verlauf (Doppelschritte der Zusammenfassung)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="205"/>
        <source>m, m/s</source>
        <translation>m, m/s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="232"/>
        <source>Gait phases and gait cycle</source>
        <translation>Gangphasen und Gangzyklus</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="237"/>
        <source>Foot pitch</source>
        <translation>Nickwinkel des Fußes</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="237"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="239"/>
        <source>Pitch rate</source>
        <translation>Nickrate</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="244"/>
        <source>HS heel strike, FF foot-flat, HO heel-off, TO toe-off (Sabatini et al. 2005). Pitch: toes up positive.</source>
        <translation>HS Fersenaufsatz, FF Fußsohlenkontakt, HO Fersenablösung, TO Zehenablösung (Sabatini et al. 2005). Nickwinkel: Zehen hoch positiv.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="290"/>
        <source>Top view; grid %1 m; colour: speed, blue slow to red fast; dots: foot-flat</source>
        <translation>Draufsicht; Raster %1 m; Farbe: Geschwindigkeit, blau langsam bis rot schnell; Punkte: Fußsohlenkontakt</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="301"/>
        <source>Flags</source>
        <translation>Markierungen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="322"/>
        <source>Foot path</source>
        <translation>Fußbahn</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="332"/>
        <source>Stride table</source>
        <translation>Doppelschritt-Tabelle</translation>
    </message>
</context>
<context>
    <name>SegmentReportWriter</name>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="57"/>
        <source>Body-worn inertial sensor: gait events from the segment&apos;s signal, stride length from a model</source>
        <translation>Am Körper getragener Inertialsensor: Gangereignisse aus dem Signal des Segments, Doppelschrittlänge aus einem Modell</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="60"/>
        <source>Summary</source>
        <translation>Zusammenfassung</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="63"/>
        <source>Strides in the summary: those with no flag. Variability (CV) only from %1 strides. Cadence in steps (both feet) per minute.</source>
        <translation>Doppelschritte in der Zusammenfassung: die ohne Markierung. Variabilität (CV) erst ab %1 Doppelschritten. Kadenz in Schritten (beide Füße) pro Minute.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="69"/>
        <source>Each step from one initial contact to the next, the side of the foot that lands (the side the weight goes to); the steps of the strides in the summary.</source>
        <translation>Jeder Schritt von einem Erstkontakt zum nächsten, die Seite des aufsetzenden Fußes (die Seite, auf die das Gewicht geht); die Schritte der Doppelschritte in der Zusammenfassung.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="73"/>
        <source>Strides, method and warnings</source>
        <translation>Doppelschritte, Methode und Warnungen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="82"/>
        <source>%1 of low quality: an implausible time or length</source>
        <translation>%1 von geringer Qualität: unplausible Dauer oder Länge</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="84"/>
        <source>%1 turning: the heading changed by more than %2 deg; </source>
        <translation>%1 in einer Kurve: die Gehrichtung änderte sich um mehr als %2°; </translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="87"/>
        <source>%1 strides found, %2 in the summary (%3). %4 initial contacts in %5 walking bouts.</source>
        <translation>%1 Doppelschritte gefunden, %2 in der Zusammenfassung (%3). %4 Initialkontakte in %5 Gehabschnitten.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="93"/>
        <source>Gait events: %1.</source>
        <translation>Gangereignisse: %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="96"/>
        <source>Turns of the trunk (yaw rate; El-Gohary et al. 2014): %1.</source>
        <translation>Drehungen des Rumpfes (Gierrate; El-Gohary et al. 2014): %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="100"/>
        <source>Stride length: not estimated (the model needs the patient&apos;s leg length or height).</source>
        <translation>Doppelschrittlänge: nicht geschätzt (das Modell braucht die Beinlänge oder Körpergröße des Patienten).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="101"/>
        <source>Stride length: %1.</source>
        <translation>Doppelschrittlänge: %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="108"/>
        <source>Gait events: %1</source>
        <translation>Gangereignisse: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="109"/>
        <location filename="../ui/report/report_segment_pdf.cpp" line="144"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="142"/>
        <source>Stride time and length over the walk (strides in the summary)</source>
        <translation>Doppelschrittdauer und -länge über den Gang (Doppelschritte in der Zusammenfassung)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="143"/>
        <source>Stride time over the walk (strides in the summary)</source>
        <translation>Doppelschrittdauer über den Gang (Doppelschritte in der Zusammenfassung)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="145"/>
        <source>s, m</source>
        <translation>s, m</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="145"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="176"/>
        <source>Flags</source>
        <translation>Markierungen</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="199"/>
        <source>Gait events and strides</source>
        <translation>Gangereignisse und Doppelschritte</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="205"/>
        <source>Stride table</source>
        <translation>Doppelschritt-Tabelle</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="222"/>
        <source>No strides.</source>
        <translation>Keine Doppelschritte.</translation>
    </message>
</context>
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
    <name>passo::AccelFlipsPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="119"/>
        <source>Accelerometer: six faces and six edges</source>
        <translation>Beschleunigungssensor: sechs Seiten und sechs Kanten</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="120"/>
        <source>Lay the sensor on each of its six faces, then on six of its edges, %1 s still each: the poses calibrate the accelerometer, the turns between them the gyroscope&apos;s gain.</source>
        <translation>Legen Sie den Sensor auf jede seiner sechs Seiten, dann auf sechs seiner Kanten, jeweils %1 s still: die Lagen kalibrieren den Beschleunigungssensor, die Drehungen dazwischen die Verstärkung des Gyroskops.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>+X up</source>
        <translation>+X oben</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>−X up</source>
        <translation>−X oben</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>+Y up</source>
        <translation>+Y oben</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>−Y up</source>
        <translation>−Y oben</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>+Z up</source>
        <translation>+Z oben</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>−Z up</source>
        <translation>−Z oben</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="138"/>
        <source>still %p %</source>
        <translation>ruhig %p %</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="145"/>
        <source>Stillness</source>
        <translation>Ruhe</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="161"/>
        <source>Edges: %1 of %2</source>
        <translation>Kanten: %1 von %2</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="166"/>
        <source>Moving: rest the sensor on an edge and let go.</source>
        <translation>In Bewegung: den Sensor auf eine Kante legen und loslassen.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="170"/>
        <source>Flat on a face: tilt it onto an edge, between two faces.</source>
        <translation>Flach auf einer Seite: auf eine Kante kippen, zwischen zwei Seiten.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="176"/>
        <source>This edge is done: rest it on another one.</source>
        <translation>Diese Kante ist erledigt: auf eine andere legen.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="186"/>
        <source>All six faces and six edges taken.</source>
        <translation>Alle sechs Seiten und sechs Kanten übernommen.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="205"/>
        <source>Moving: put the sensor down on a face and let go.</source>
        <translation>Bewegung: legen Sie den Sensor auf eine Seite und lassen Sie los.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="209"/>
        <source>Not flat (%1° off a face): lay it flat on the table.</source>
        <translation>Nicht flach (%1° neben einer Seite): flach auf den Tisch legen.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="213"/>
        <source>This face is done: turn the sensor to a face not yet ticked.</source>
        <translation>Diese Seite ist erledigt: drehen Sie den Sensor auf eine noch nicht abgehakte Seite.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="222"/>
        <source>All six faces taken: now six edges.</source>
        <translation>Alle sechs Seiten übernommen: jetzt sechs Kanten.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="180"/>
        <location filename="../ui/calibration_wizard.cpp" line="216"/>
        <source>Hold still…</source>
        <translation>Still halten…</translation>
    </message>
</context>
<context>
    <name>passo::AuditLogView</name>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>When (UTC)</source>
        <translation>Wann (UTC)</translation>
    </message>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>User</source>
        <translation>Benutzer</translation>
    </message>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>Action</source>
        <translation>Aktion</translation>
    </message>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>Details</source>
        <translation>Einzelheiten</translation>
    </message>
</context>
<context>
    <name>passo::CalibrationPage</name>
    <message>
        <location filename="../ui/calibration_page.cpp" line="14"/>
        <source>&lt;h2&gt;Calibration&lt;/h2&gt;&lt;p&gt;Calibrate the sensor in the room before the walk (Sabatini: body-fixed sensors need frequent calibration): the sensor on each of its six faces and six of its edges on the table (the turns between them calibrate the gyroscope as well as the accelerometer), a gyroscope rest, a magnetometer rotation away from metal. It takes about three minutes; the wizard guides each step.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Kalibrierung&lt;/h2&gt;&lt;p&gt;Kalibrieren Sie den Sensor im Raum vor dem Gehen (Sabatini: am Körper getragene Sensoren brauchen häufige Kalibrierung): der Sensor auf jeder seiner sechs Flächen und auf sechs seiner Kanten auf dem Tisch (die Drehungen dazwischen kalibrieren das Gyroskop wie den Beschleunigungssensor), eine Ruhephase des Gyroskops, eine Drehung des Magnetometers fern von Metall. Das dauert etwa drei Minuten; der Assistent führt durch jeden Schritt.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="19"/>
        <source>Start the calibration wizard</source>
        <translation>Kalibrierungsassistent starten</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="20"/>
        <source>Skip: the device is factory-calibrated</source>
        <translation>Überspringen: das Gerät ist werkskalibriert</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="40"/>
        <source>Calibration saved for %1.</source>
        <translation>Kalibrierung für %1 gespeichert.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="41"/>
        <source>No calibration saved.</source>
        <translation>Keine Kalibrierung gespeichert.</translation>
    </message>
</context>
<context>
    <name>passo::CalibrationWizard</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="517"/>
        <source>Calibration</source>
        <translation>Kalibrierung</translation>
    </message>
</context>
<context>
    <name>passo::CsvMappingDialog</name>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="37"/>
        <source>Import another CSV layout</source>
        <translation>CSV in anderem Format importieren</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="39"/>
        <source>Which of the file&apos;s columns hold each sensor&apos;s x, y and z, and in which units. The accelerometer reads specific force (+1 g up at rest).</source>
        <translation>Welche Spalten der Datei x, y und z jedes Sensors enthalten, und in welchen Einheiten. Der Beschleunigungssensor misst die spezifische Kraft (+1 g nach oben in Ruhe).</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="43"/>
        <source>Accelerometer x, y, z</source>
        <translation>Beschleunigungssensor x, y, z</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="43"/>
        <source>Gyroscope x, y, z</source>
        <translation>Gyroskop x, y, z</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="43"/>
        <source>Magnetometer x, y, z</source>
        <translation>Magnetometer x, y, z</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="50"/>
        <source>none</source>
        <translation>keine</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="50"/>
        <source>choose</source>
        <translation>wählen</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="61"/>
        <source>none: rows at the sample rate</source>
        <translation>keine: Zeilen mit der Abtastrate</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="67"/>
        <source>Time</source>
        <translation>Zeit</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="71"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="73"/>
        <source>Sample rate</source>
        <translation>Abtastrate</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="76"/>
        <source>not known</source>
        <translation>unbekannt</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="78"/>
        <source>Sensor placement</source>
        <translation>Sensorposition</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="84"/>
        <source>Import</source>
        <translation>Importieren</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="100"/>
        <source>Choose the accelerometer&apos;s x, y and z columns.</source>
        <translation>Die Spalten x, y und z des Beschleunigungssensors wählen.</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="101"/>
        <source>Choose the gyroscope&apos;s x, y and z columns.</source>
        <translation>Die Spalten x, y und z des Gyroskops wählen.</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="102"/>
        <source>Choose all three magnetometer columns, or none.</source>
        <translation>Alle drei Spalten des Magnetometers wählen, oder keine.</translation>
    </message>
</context>
<context>
    <name>passo::DeviceStream</name>
    <message>
        <location filename="../ui/device_stream.cpp" line="60"/>
        <source>The simulated device could not start: %1</source>
        <translation>Das simulierte Gerät startet nicht: %1</translation>
    </message>
    <message>
        <location filename="../ui/device_stream.cpp" line="64"/>
        <source>The simulated device stopped: %1</source>
        <translation>Das simulierte Gerät hat angehalten: %1</translation>
    </message>
</context>
<context>
    <name>passo::GaitCycleChart</name>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="43"/>
        <source>%1: mean ± SD of %2 cycles</source>
        <translation>%1: Mittelwert ± SA von %2 Zyklen</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="46"/>
        <source>Gait cycle (%)</source>
        <translation>Gangzyklus (%)</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="74"/>
        <source>± SD</source>
        <translation>± SA</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="77"/>
        <source>mean</source>
        <translation>Mittelwert</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="80"/>
        <source>toe-off</source>
        <translation>Zehenablösung</translation>
    </message>
</context>
<context>
    <name>passo::GaitPhaseChart</name>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="52"/>
        <location filename="../ui/gait_phase_chart.cpp" line="202"/>
        <source>Gait phases: foot pitch rate, stance shaded</source>
        <translation>Gangphasen: Nickrate des Fußes, Standphase schattiert</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="60"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="62"/>
        <location filename="../ui/gait_phase_chart.cpp" line="205"/>
        <location filename="../ui/gait_phase_chart.cpp" line="250"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="74"/>
        <source>stance</source>
        <translation>Standphase</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="79"/>
        <source>selected stride</source>
        <translation>gewählter Doppelschritt</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="84"/>
        <location filename="../ui/gait_phase_chart.cpp" line="204"/>
        <source>pitch rate</source>
        <translation>Nickrate</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="155"/>
        <source>heel strike</source>
        <translation>Fersenaufsatz</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="156"/>
        <source>foot-flat</source>
        <translation>Fußsohlenkontakt</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="157"/>
        <source>heel-off</source>
        <translation>Fersenablösung</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="158"/>
        <source>toe-off</source>
        <translation>Zehenablösung</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="160"/>
        <source>initial contact</source>
        <translation>Initialkontakt</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="160"/>
        <source>initial contact, left</source>
        <translation>Initialkontakt, links</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="161"/>
        <source>initial contact, right</source>
        <translation>Initialkontakt, rechts</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="162"/>
        <source>initial contact, side unknown</source>
        <translation>Initialkontakt, Seite unbekannt</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="163"/>
        <source>final contact</source>
        <translation>Endkontakt</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="246"/>
        <source>Gait events: vertical acceleration of the lower back</source>
        <translation>Gangereignisse: vertikale Beschleunigung des unteren Rückens</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="247"/>
        <source>Gait events: sagittal angular rate of the shank, stance shaded</source>
        <translation>Gangereignisse: sagittale Winkelgeschwindigkeit des Unterschenkels, Standphase schattiert</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="248"/>
        <source>Gait events: sagittal angular rate of the thigh</source>
        <translation>Gangereignisse: sagittale Winkelgeschwindigkeit des Oberschenkels</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="250"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
</context>
<context>
    <name>passo::GyroRestPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="244"/>
        <source>Gyroscope: rest</source>
        <translation>Gyroskop: Ruhe</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="252"/>
        <source>Leave the sensor still on the table for %1 s. The countdown starts again if it moves.</source>
        <translation>Lassen Sie den Sensor %1 s ruhig auf dem Tisch liegen. Der Countdown beginnt neu, wenn er sich bewegt.</translation>
    </message>
</context>
<context>
    <name>passo::LiveChart</name>
    <message>
        <location filename="../ui/live_chart.cpp" line="28"/>
        <source>Device time (s)</source>
        <translation>Gerätezeit (s)</translation>
    </message>
</context>
<context>
    <name>passo::MagRotationPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="287"/>
        <source>Magnetometer: rotation</source>
        <translation>Magnetometer: Drehung</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="288"/>
        <source>Away from metal, turn the sensor slowly in every direction, like painting the inside of a ball, until the coverage reaches %1 %.</source>
        <translation>Fern von Metall den Sensor langsam in alle Richtungen drehen, als würden Sie eine Kugel innen anmalen, bis die Abdeckung %1 % erreicht.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="293"/>
        <source>sphere covered: %p %</source>
        <translation>Kugel abgedeckt: %p %</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="300"/>
        <source>Field directions seen (the whole map is the whole sphere)</source>
        <translation>Gesehene Feldrichtungen (die ganze Karte ist die ganze Kugel)</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="308"/>
        <source>around (°)</source>
        <translation>rundum (°)</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="311"/>
        <source>up / down</source>
        <translation>oben / unten</translation>
    </message>
</context>
<context>
    <name>passo::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="48"/>
        <source>Passo — gait assessment</source>
        <translation>Passo — Ganganalyse</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="103"/>
        <source>Ready</source>
        <translation>Bereit</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="132"/>
        <source>Session started for %1: calibrate, then record</source>
        <translation>Sitzung für %1 begonnen: kalibrieren, dann aufnehmen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="143"/>
        <source>The workspace could not be opened: %1</source>
        <translation>Der Arbeitsbereich konnte nicht geöffnet werden: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/main_window.cpp" line="149"/>
        <source>%n unfinished recording(s) recovered in the workspace</source>
        <translation>
            <numerusform>%n unvollendete Aufnahme im Arbeitsbereich wiederhergestellt</numerusform>
            <numerusform>%n unvollendete Aufnahmen im Arbeitsbereich wiederhergestellt</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="166"/>
        <source>&amp;File</source>
        <translation>&amp;Datei</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="167"/>
        <source>&amp;Open recording…</source>
        <translation>Aufnahme ö&amp;ffnen…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="169"/>
        <source>&amp;Import APDM or Xsens export…</source>
        <translation>APDM- oder Xsens-Export &amp;importieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="170"/>
        <source>Import another CSV &amp;layout…</source>
        <translation>CSV in anderem &amp;Format importieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="172"/>
        <source>E&amp;xport patient…</source>
        <translation>Patient e&amp;xportieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="173"/>
        <source>Im&amp;port patient…</source>
        <translation>Patient im&amp;portieren…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="175"/>
        <source>&amp;Quit</source>
        <translation>&amp;Beenden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="178"/>
        <source>&amp;Settings</source>
        <translation>&amp;Einstellungen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="179"/>
        <source>&amp;Language…</source>
        <translation>&amp;Sprache…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="181"/>
        <source>&amp;Help</source>
        <translation>&amp;Hilfe</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="182"/>
        <source>Audit &amp;log…</source>
        <translation>Prüf&amp;protokoll…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="183"/>
        <source>&amp;About Passo</source>
        <translation>Ü&amp;ber Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="189"/>
        <source>choose the patient on the Patient &amp; session page first</source>
        <translation>zuerst den Patienten auf der Seite Patient und Sitzung wählen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="201"/>
        <source>%1 exported to %2</source>
        <translation>%1 exportiert nach %2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="207"/>
        <location filename="../ui/main_window.cpp" line="406"/>
        <source>no workspace is open</source>
        <translation>kein Arbeitsbereich ist geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="217"/>
        <source>%1 is not a patient export (not JSON)</source>
        <translation>%1 ist kein Patientenexport (kein JSON)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="226"/>
        <source>%1 imported with their sessions</source>
        <translation>%1 mit den Sitzungen importiert</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="235"/>
        <location filename="../ui/main_window.cpp" line="238"/>
        <source>Export patient</source>
        <translation>Patient exportieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="235"/>
        <location filename="../ui/main_window.cpp" line="243"/>
        <source>Passo patient exports (*.json)</source>
        <translation>Passo-Patientenexporte (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="243"/>
        <location filename="../ui/main_window.cpp" line="246"/>
        <source>Import patient</source>
        <translation>Patient importieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="252"/>
        <location filename="../ui/main_window.cpp" line="253"/>
        <source>Could not open the recording</source>
        <translation>Die Aufnahme konnte nicht geöffnet werden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="258"/>
        <source>Opened %1</source>
        <translation>%1 geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="267"/>
        <source>Opened %1 with the %2 sensor&apos;s %3</source>
        <translation>%1 geöffnet, mit %3 des Sensors %2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="270"/>
        <source>The thigh recording was not added: %1</source>
        <translation>Die Oberschenkelaufnahme wurde nicht hinzugefügt: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="272"/>
        <source>The other foot&apos;s recording was not compared: %1</source>
        <translation>Die Aufnahme des anderen Fußes wurde nicht verglichen: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="284"/>
        <source>Opened %1; the %2 sensor&apos;s recording is %3 (File &gt; Open recording)</source>
        <translation>%1 geöffnet; die Aufnahme des Sensors %2 ist %3 (Datei &gt; Aufnahme öffnen)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="289"/>
        <source>Open recording</source>
        <translation>Aufnahme öffnen</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="290"/>
        <source>Passo recordings (*.csv)</source>
        <translation>Passo-Aufnahmen (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="305"/>
        <source>The export holds %1 sensors: choose one.</source>
        <translation>Der Export enthält %1 Sensoren: einen wählen.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="306"/>
        <source>The export holds no sensor &apos;%1&apos;.</source>
        <translation>Der Export enthält keinen Sensor &apos;%1&apos;.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="315"/>
        <source>Import an export</source>
        <translation>Export importieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>APDM or Xsens exports (*.csv *.txt)</source>
        <translation>APDM- oder Xsens-Exporte (*.csv *.txt)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="323"/>
        <source>Sample rate</source>
        <translation>Abtastrate</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="324"/>
        <source>The export does not say its sample rate. Sample rate (Hz):</source>
        <translation>Der Export nennt seine Abtastrate nicht. Abtastrate (Hz):</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>The export holds several sensors. Sensor:</source>
        <translation>Der Export enthält mehrere Sensoren. Sensor:</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="345"/>
        <location filename="../ui/main_window.cpp" line="346"/>
        <source>Could not import the export</source>
        <translation>Der Export konnte nicht importiert werden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Import another CSV layout</source>
        <translation>CSV in anderem Format importieren</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>CSV files (*.csv *.txt)</source>
        <translation>CSV-Dateien (*.csv *.txt)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="389"/>
        <location filename="../ui/main_window.cpp" line="390"/>
        <source>Could not import the file</source>
        <translation>Die Datei konnte nicht importiert werden</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="399"/>
        <source>Language</source>
        <translation>Sprache</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="399"/>
        <source>Language (applies at the next start):</source>
        <translation>Sprache (gilt ab dem nächsten Start):</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="406"/>
        <location filename="../ui/main_window.cpp" line="415"/>
        <source>Audit log</source>
        <translation>Prüfprotokoll</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="410"/>
        <source>Audit log of %1</source>
        <translation>Prüfprotokoll von %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="429"/>
        <source>About Passo</source>
        <translation>Über Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="430"/>
        <source>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Clinical gait assessment with body-worn inertial sensors.&lt;/p&gt;&lt;p&gt;Algorithm version %2&lt;/p&gt;&lt;p&gt;Open source. The demo walk is x-io Technologies&apos; Gait-Tracking recording (MIT licence).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Klinische Ganganalyse mit am Körper getragenen Inertialsensoren.&lt;/p&gt;&lt;p&gt;Algorithmusversion %2&lt;/p&gt;&lt;p&gt;Open Source. Der Demo-Gang ist die Gait-Tracking-Aufnahme von x-io Technologies (MIT-Lizenz).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>passo::PathView</name>
    <message>
        <location filename="../ui/path_view.cpp" line="173"/>
        <source>speed (m/s)</source>
        <translation>Geschwindigkeit (m/s)</translation>
    </message>
</context>
<context>
    <name>passo::PatientPage</name>
    <message>
        <location filename="../ui/patient_page.cpp" line="44"/>
        <source>Search by id or name</source>
        <translation>Nach Kennung oder Name suchen</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="51"/>
        <source>New patient</source>
        <translation>Neuer Patient</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="59"/>
        <source>e.g. P-0042 (no names needed)</source>
        <translation>z. B. P-0042 (keine Namen nötig)</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="63"/>
        <source>not given</source>
        <translation>nicht angegeben</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="67"/>
        <source>not recorded</source>
        <translation>nicht erfasst</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="68"/>
        <source>female</source>
        <translation>weiblich</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="69"/>
        <source>male</source>
        <translation>männlich</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="70"/>
        <source>other</source>
        <translation>divers</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="77"/>
        <source>Patient id</source>
        <translation>Patientenkennung</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="78"/>
        <source>Name (optional)</source>
        <translation>Name (optional)</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="79"/>
        <source>Birth year</source>
        <translation>Geburtsjahr</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="80"/>
        <source>Sex</source>
        <translation>Geschlecht</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="81"/>
        <source>Height</source>
        <translation>Körpergröße</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="82"/>
        <source>Leg length</source>
        <translation>Beinlänge</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="83"/>
        <source>Foot length</source>
        <translation>Fußlänge</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="84"/>
        <source>Notes</source>
        <translation>Notizen</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="85"/>
        <source>Save patient</source>
        <translation>Patient speichern</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="88"/>
        <source>Patient saved</source>
        <translation>Patient gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="90"/>
        <source>Patient</source>
        <translation>Patient</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="102"/>
        <source>none</source>
        <translation>keiner</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="107"/>
        <source>A second sensor recorded at the same time: the other foot, or the thigh of the shank&apos;s leg (double-segment stride length)</source>
        <translation>Ein zweiter, gleichzeitig aufgenommener Sensor: der andere Fuß oder der Oberschenkel des Beins mit dem Unterschenkelsensor (Doppelschrittlänge aus zwei Segmenten)</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="111"/>
        <source>Start the session</source>
        <translation>Sitzung beginnen</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="124"/>
        <source>Test protocol</source>
        <translation>Testprotokoll</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="125"/>
        <source>Sensor placement</source>
        <translation>Sensorposition</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="126"/>
        <source>Second sensor</source>
        <translation>Zweiter Sensor</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="127"/>
        <source>New session</source>
        <translation>Neue Sitzung</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="147"/>
        <source>Mark 14 m on the floor; the patient walks at their usual speed; the middle 10 m count.</source>
        <translation>Markieren Sie 14 m am Boden; der Patient geht in gewohntem Tempo; die mittleren 10 m zählen.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="149"/>
        <source>Two minutes of walking as far as possible, turning at the cones.</source>
        <translation>Zwei Minuten so weit wie möglich gehen, an den Hütchen wenden.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="151"/>
        <source>Six minutes back and forth along a 30 m corridor; rests are allowed, the clock runs on.</source>
        <translation>Sechs Minuten hin und her auf einem 30-m-Flur; Pausen sind erlaubt, die Zeit läuft weiter.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="153"/>
        <source>From a chair: stand up, walk 3 m, turn, walk back, sit down.</source>
        <translation>Vom Stuhl: aufstehen, 3 m gehen, wenden, zurückgehen, hinsetzen.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="155"/>
        <source>Set the belt speed and incline; record once the walking is steady.</source>
        <translation>Bandgeschwindigkeit und Steigung einstellen; aufnehmen, sobald das Gehen gleichmäßig ist.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="157"/>
        <source>Walk at the usual speed along a straight path, with turns if needed.</source>
        <translation>In gewohntem Tempo geradeaus gehen, bei Bedarf mit Wendungen.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="160"/>
        <source>Strap the sensor on the instep, x forward if the strap allows (any orientation works).</source>
        <translation>Den Sensor auf dem Fußrücken befestigen, x nach vorn, wenn der Gurt es erlaubt (jede Ausrichtung funktioniert).</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="225"/>
        <source>No workspace is open.</source>
        <translation>Kein Arbeitsbereich geöffnet.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="230"/>
        <source>Give the patient an id (a pseudonym such as P-0042).</source>
        <translation>Geben Sie dem Patienten eine Kennung (ein Pseudonym wie P-0042).</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="241"/>
        <source>The patient could not be saved: %1</source>
        <translation>Der Patient konnte nicht gespeichert werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="254"/>
        <source>The second sensor is on %1 too: choose another segment for it</source>
        <translation>Der zweite Sensor ist auch auf %1: wählen Sie für ihn ein anderes Segment</translation>
    </message>
</context>
<context>
    <name>passo::RecordingPage</name>
    <message>
        <location filename="../ui/recording_page.cpp" line="62"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="63"/>
        <source>until stopped</source>
        <translation>bis zum Anhalten</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="64"/>
        <source>Refresh</source>
        <translation>Aktualisieren</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="72"/>
        <source>Where the sensor is strapped: the session&apos;s placement (Patient and session)</source>
        <translation>Wo der Sensor befestigt ist: die Sensorposition der Sitzung (Patient und Sitzung)</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="73"/>
        <source>Sensor placement</source>
        <translation>Sensorposition</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="74"/>
        <source>Device</source>
        <translation>Gerät</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="75"/>
        <source>Second sensor&apos;s device</source>
        <translation>Gerät des zweiten Sensors</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="76"/>
        <source>Protocol</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="77"/>
        <source>Duration</source>
        <translation>Dauer</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="81"/>
        <source>Start recording</source>
        <translation>Aufnahme starten</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="82"/>
        <source>Stop</source>
        <translation>Anhalten</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="92"/>
        <source>Mark way-point</source>
        <translation>Wegpunkt markieren</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="93"/>
        <source>Note this moment in the recording (a cone passed, a turn) (W)</source>
        <translation>Diesen Moment in der Aufnahme vermerken (Hütchen passiert, Wendung) (W)</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="104"/>
        <source> steps/min</source>
        <translation> Schritte/min</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="105"/>
        <source>off</source>
        <translation>aus</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="122"/>
        <source>Metronome</source>
        <translation>Metronom</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="127"/>
        <source>Not recording.</source>
        <translation>Keine Aufnahme.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="134"/>
        <source>Angular rate, last 10 s</source>
        <translation>Drehrate, letzte 10 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="134"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="135"/>
        <source>Specific force, last 10 s</source>
        <translation>Spezifische Kraft, letzte 10 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="135"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="136"/>
        <source>Magnetic field, last 10 s</source>
        <translation>Magnetfeld, letzte 10 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="136"/>
        <source>field</source>
        <translation>Feld</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="179"/>
        <source>Recording problem (%1): %2</source>
        <translation>Aufnahmeproblem (%1): %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="196"/>
        <source>Simulated device (a walking patient)</source>
        <translation>Simuliertes Gerät (ein gehender Patient)</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="168"/>
        <source>Recording problem: %1</source>
        <translation>Problem bei der Aufnahme: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="223"/>
        <source>&lt;b&gt;%1&lt;/b&gt; and &lt;b&gt;%2&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; und &lt;b&gt;%2&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="232"/>
        <source>Both sensors are on %1: choose the second sensor&apos;s own device</source>
        <translation>Beide Sensoren sind auf %1: wählen Sie das eigene Gerät des zweiten Sensors</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="238"/>
        <source>The simulated device walks a foot, a shank or a thigh, not a %1: choose a sensor</source>
        <translation>Das simulierte Gerät geht mit einem Fuß, Unterschenkel oder Oberschenkel, nicht mit %1: wählen Sie einen Sensor</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="299"/>
        <source>Recording to %1</source>
        <translation>Aufnahme nach %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="334"/>
        <location filename="../ui/recording_page.cpp" line="390"/>
        <source>Strides: %1</source>
        <translation>Doppelschritte: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="335"/>
        <source>%1 s of %2 s</source>
        <translation>%1 s von %2 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="336"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="347"/>
        <source>%1 samples, %2 Hz; %3 lost, %4 corrupted</source>
        <translation>%1 Messwerte, %2 Hz; %3 verloren, %4 beschädigt</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="353"/>
        <source>&lt;b&gt;The device is disconnected&lt;/b&gt;: reconnecting… </source>
        <translation>&lt;b&gt;Das Gerät ist getrennt&lt;/b&gt;: Verbindung wird wiederhergestellt… </translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="355"/>
        <source>&lt;b style=&apos;color:#a33a00&apos;&gt;Data is being lost on the link&lt;/b&gt; (move closer, check the cable): </source>
        <translation>&lt;b style=&apos;color:#a33a00&apos;&gt;Auf der Verbindung gehen Daten verloren&lt;/b&gt; (näher herangehen, Kabel prüfen): </translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="396"/>
        <location filename="../ui/recording_page.cpp" line="398"/>
        <source>Recorded %1 samples to %2</source>
        <translation>%1 Messwerte aufgenommen nach %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="414"/>
        <source>10 m walk: the patient walks 14 m at their usual speed; the middle 10 m are timed. Stop after the line.</source>
        <translation>10-m-Gehtest: der Patient geht 14 m in gewohntem Tempo; die mittleren 10 m werden gemessen. Nach der Linie anhalten.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="416"/>
        <source>2-minute walk: walk as far as possible for two minutes, turning at the cones.</source>
        <translation>2-Minuten-Gehtest: zwei Minuten so weit wie möglich gehen, an den Hütchen wenden.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="418"/>
        <source>6-minute walk: walk as far as possible for six minutes back and forth along the corridor; rests are allowed.</source>
        <translation>6-Minuten-Gehtest: sechs Minuten so weit wie möglich auf dem Flur hin und her gehen; Pausen sind erlaubt.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="421"/>
        <source>Timed Up and Go: stand up from the chair, walk 3 m, turn, walk back and sit down. Mark a way-point (W) at &quot;go&quot; and when seated again: the test is timed between them, and a foot or lower-back sensor splits it into rise, walk out, turn, walk back, turn and sit.</source>
        <translation>Timed Up and Go: vom Stuhl aufstehen, 3 m gehen, umdrehen, zurückgehen und hinsetzen. Einen Wegpunkt (W) beim „Los“ und beim Wiederhinsetzen markieren: der Test wird dazwischen gemessen, und ein Sensor am Fuß oder am unteren Rücken teilt ihn in Aufstehen, Hinweg, Wende, Rückweg, Drehen und Hinsetzen.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="425"/>
        <source>Free walk: walk at the usual speed; stop when enough strides are recorded.</source>
        <translation>Freies Gehen: in gewohntem Tempo gehen; anhalten, wenn genug Doppelschritte aufgenommen sind.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="427"/>
        <source>Treadmill: set the belt speed and incline, wait for steady walking, then record.</source>
        <translation>Laufband: Geschwindigkeit und Steigung einstellen, auf gleichmäßiges Gehen warten, dann aufnehmen.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="441"/>
        <source>Way-point %1 marked</source>
        <translation>Wegpunkt %1 markiert</translation>
    </message>
</context>
<context>
    <name>passo::ReportPage</name>
    <message>
        <location filename="../ui/report_page.cpp" line="38"/>
        <source>e.g. Dr A. Rossi</source>
        <translation>z. B. Dr. A. Rossi</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="41"/>
        <source>Printed in the report&apos;s interpretation box. Left empty, the box is there to be written by hand.</source>
        <translation>Wird in das Beurteilungsfeld des Befunds gedruckt. Leer bleibt das Feld zum Ausfüllen von Hand.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="46"/>
        <source>Clinician</source>
        <translation>Untersucher</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="47"/>
        <source>Clinical interpretation</source>
        <translation>Klinische Beurteilung</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="50"/>
        <source>Save the report (PDF)…</source>
        <translation>Befund speichern (PDF)…</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="51"/>
        <source>Export the strides (CSV)…</source>
        <translation>Doppelschritte exportieren (CSV)…</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="78"/>
        <source>Page width</source>
        <translation>Seitenbreite</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="79"/>
        <source>Whole page</source>
        <translation>Ganze Seite</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="115"/>
        <source>No walk to report yet: record one, or open a recording, and review it.</source>
        <translation>Noch kein Gang für einen Befund: nehmen Sie einen auf oder öffnen Sie eine Aufnahme und werten Sie sie aus.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="116"/>
        <source>The report&apos;s pages show here once a walk is reviewed.</source>
        <translation>Die Seiten des Befunds erscheinen hier, sobald ein Gang geprüft ist.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="121"/>
        <source>no patient</source>
        <translation>kein Patient</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="121"/>
        <source>patient %1</source>
        <translation>Patient %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="124"/>
        <source>The report of %1 (%2), as reviewed: the corrections made in Review are in it.</source>
        <translation>Der Befund von %1 (%2), wie ausgewertet: die Korrekturen der Auswertung sind enthalten.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="156"/>
        <source>The session&apos;s interpretation could not be read: %1</source>
        <translation>Die Beurteilung der Sitzung konnte nicht gelesen werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="162"/>
        <source>Kept with the session, written %1.</source>
        <translation>Bei der Sitzung gespeichert, geschrieben am %1.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="166"/>
        <source>This walk is no session of the workspace: its interpretation is in its PDF only.</source>
        <translation>Diese Aufnahme ist keine Sitzung des Arbeitsbereichs: ihre Beurteilung steht nur in ihrem PDF.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="178"/>
        <source>The interpretation was not kept in the workspace: %1</source>
        <translation>Die Beurteilung wurde nicht im Arbeitsbereich gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="182"/>
        <source>Kept with the session.</source>
        <translation>Bei der Sitzung gespeichert.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="200"/>
        <source>No preview: no temporary folder (%1).</source>
        <translation>Keine Vorschau: kein temporärer Ordner (%1).</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="222"/>
        <source>Writing the report&apos;s pages...</source>
        <translation>Die Seiten des Befunds werden geschrieben...</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="228"/>
        <source>No preview: the report could not be written: %1</source>
        <translation>Keine Vorschau: der Befund konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="233"/>
        <source>No preview: the report&apos;s PDF could not be read back.</source>
        <translation>Keine Vorschau: das PDF des Befunds konnte nicht wieder gelesen werden.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report_page.cpp" line="237"/>
        <source>The report as it will be saved: %n page(s).</source>
        <translation>
            <numerusform>Der Befund, wie er gespeichert wird: %n Seite.</numerusform>
            <numerusform>Der Befund, wie er gespeichert wird: %n Seiten.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>passo::ResultPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="375"/>
        <source>Result</source>
        <translation>Ergebnis</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="381"/>
        <source>The calibration from the recorded steps. Save it to use it for this sensor&apos;s recordings.</source>
        <translation>Die Kalibrierung aus den aufgenommenen Schritten. Speichern Sie sie, um sie für die Aufnahmen dieses Sensors zu verwenden.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="377"/>
        <source>Save to the workspace</source>
        <translation>Im Arbeitsbereich speichern</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="405"/>
        <source>&lt;h3&gt;Accelerometer&lt;/h3&gt;&lt;p&gt;%1 poses; residual |f| − g: %2 m/s² RMS.&lt;br&gt;Scale factors %3 counts per m/s²; axes off their nominal directions %4°.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Beschleunigungssensor&lt;/h3&gt;&lt;p&gt;%1 Lagen; Rest |f| − g: %2 m/s² RMS.&lt;br&gt;Skalenfaktoren %3 Zähler pro m/s²; Achsen neben ihrer Sollrichtung %4°.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="413"/>
        <source>&lt;h3&gt;Accelerometer&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Beschleunigungssensor&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="420"/>
        <source>&lt;h3&gt;Gyroscope&lt;/h3&gt;&lt;p&gt;Bias %1 °/s from %2 s of rest.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Gyroskop&lt;/h3&gt;&lt;p&gt;Nullpunkt %1 °/s aus %2 s Ruhe.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="429"/>
        <source>&lt;p&gt;Gain and axes from the turns between the accelerometer&apos;s poses (Tedaldi et al. 2014): scale factors %1 counts per rad/s; axes off their nominal directions %2°.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Verstärkung und Achsen aus den Drehungen zwischen den Lagen des Beschleunigungssensors (Tedaldi et al. 2014): Skalenfaktoren %1 Zähler pro rad/s; Achsen neben ihrer Sollrichtung %2°.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="434"/>
        <source>&lt;p&gt;Gain: nominal, not fitted from the accelerometer&apos;s poses: %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Verstärkung: nominal, nicht aus den Lagen des Beschleunigungssensors angepasst: %1.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="439"/>
        <source>&lt;h3&gt;Gyroscope&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Gyroskop&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="449"/>
        <source>&lt;h3&gt;Magnetometer&lt;/h3&gt;&lt;p&gt;Hard iron %1; %2 % of the sphere covered, %3 samples used, %4 rejected.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Magnetometer&lt;/h3&gt;&lt;p&gt;Hard Iron %1; %2 % der Kugel abgedeckt, %3 Messwerte verwendet, %4 verworfen.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="456"/>
        <source>&lt;h3&gt;Magnetometer&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Magnetometer&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="461"/>
        <source>&lt;p&gt;Every step was skipped: the device&apos;s own calibration is used.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Alle Schritte übersprungen: die Kalibrierung des Geräts wird verwendet.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="474"/>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="481"/>
        <source>&lt;p&gt;This is the first calibration of this sensor.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Dies ist die erste Kalibrierung dieses Sensors.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="484"/>
        <source>&lt;h3&gt;Against the previous calibration&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Gegenüber der vorigen Kalibrierung&lt;/h3&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="487"/>
        <source>&lt;p&gt;Accelerometer: scale changed %1 %, an axis turned up to %2°.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Beschleunigungssensor: Skala um %1 % geändert, eine Achse bis zu %2° gedreht.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="493"/>
        <source>&lt;p&gt;Gyroscope: bias changed %1 rad/s.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Gyroskop: Nullpunkt um %1 rad/s geändert.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="504"/>
        <source>Saved</source>
        <translation>Gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="504"/>
        <source>Not saved: %1</source>
        <translation>Nicht gespeichert: %1</translation>
    </message>
</context>
<context>
    <name>passo::ReviewPage</name>
    <message>
        <location filename="../ui/review_page.cpp" line="79"/>
        <source>No recording open. Use File &gt; Open recording, or start Passo with --demo.</source>
        <translation>Keine Aufnahme geöffnet. Verwenden Sie Datei &gt; Aufnahme öffnen oder starten Sie Passo mit --demo.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="255"/>
        <source>Top view</source>
        <translation>Draufsicht</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="256"/>
        <source>Side view</source>
        <translation>Seitenansicht</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="106"/>
        <source>Gait phases and cycle</source>
        <translation>Gangphasen und Zyklus</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="107"/>
        <source>Over the walk</source>
        <translation>Im Verlauf</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="108"/>
        <source>Signals</source>
        <translation>Signale</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="110"/>
        <source>Visits</source>
        <translation>Besuche</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="131"/>
        <location filename="../ui/review_page.cpp" line="1102"/>
        <source>Correction refused: %1</source>
        <translation>Korrektur abgelehnt: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="176"/>
        <source>Undo</source>
        <translation>Rückgängig</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="176"/>
        <source>Undo the last correction</source>
        <translation>Letzte Korrektur rückgängig machen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="178"/>
        <source>Redo</source>
        <translation>Wiederholen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="178"/>
        <source>Redo the correction</source>
        <translation>Korrektur wiederholen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="185"/>
        <source>Exclude / include</source>
        <translation>Ausschließen / einschließen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="185"/>
        <source>Leave the selected stride out of the summary, or take it back</source>
        <translation>Den gewählten Doppelschritt aus der Zusammenfassung nehmen oder wieder aufnehmen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="188"/>
        <source>HS ◀</source>
        <translation>HS ◀</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="188"/>
        <source>Heel strike of the selected stride 10 ms earlier</source>
        <translation>Fersenaufsatz des gewählten Doppelschritts 10 ms früher</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="191"/>
        <source>HS ▶</source>
        <translation>HS ▶</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="191"/>
        <source>Heel strike of the selected stride 10 ms later</source>
        <translation>Fersenaufsatz des gewählten Doppelschritts 10 ms später</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="194"/>
        <source>TO ◀</source>
        <translation>TO ◀</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="194"/>
        <source>Toe-off of the selected stride 10 ms earlier</source>
        <translation>Zehenablösung des gewählten Doppelschritts 10 ms früher</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="197"/>
        <source>TO ▶</source>
        <translation>TO ▶</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="197"/>
        <source>Toe-off of the selected stride 10 ms later</source>
        <translation>Zehenablösung des gewählten Doppelschritts 10 ms später</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="200"/>
        <source>Personal K…</source>
        <translation>Persönliches K…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="201"/>
        <source>This recording is a walk of known distance (a 10 m walk test): fit the patient&apos;s stride-length constant for this sensor and store it with the patient</source>
        <translation>Diese Aufnahme ist ein Gang bekannter Länge (ein 10-m-Gehtest): die Schrittlängenkonstante des Patienten für diesen Sensor anpassen und beim Patienten speichern</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="205"/>
        <source>Speed calibration…</source>
        <translation>Geschwindigkeitskalibrierung…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="206"/>
        <source>This recording and two or more of the same sensor at other paces, each a walk of known distance: fit the patient&apos;s stride length against walking speed (L = a V + b) and store it with the patient</source>
        <translation>Diese Aufzeichnung und zwei oder mehr desselben Sensors in anderen Tempi, jede eine Gehstrecke bekannter Länge: die Doppelschrittlänge des Patienten über der Gehgeschwindigkeit anpassen (L = a V + b) und beim Patienten speichern</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="211"/>
        <source>Thigh sensor…</source>
        <translation>Oberschenkelsensor…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="212"/>
        <source>Add the same leg&apos;s thigh recording (one time base): stride length from the thigh and shank double-segment model (Aminian et al. 2002)</source>
        <translation>Die Oberschenkelaufnahme desselben Beins hinzufügen (eine Zeitbasis): Doppelschrittlänge aus dem Zwei-Segment-Modell von Ober- und Unterschenkel (Aminian et al. 2002)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="216"/>
        <source>Other foot…</source>
        <translation>Anderer Fuß…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="217"/>
        <source>Add the other foot&apos;s recording of the same walk: left-right symmetry in the summary and the report</source>
        <translation>Die Aufnahme des anderen Fußes desselben Gangs hinzufügen: Links-rechts-Symmetrie in Zusammenfassung und Bericht</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="220"/>
        <source>Show the other foot</source>
        <translation>Anderen Fuß zeigen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="221"/>
        <source>Show the other foot&apos;s strides, plots and path; this foot&apos;s stay compared</source>
        <translation>Doppelschritte, Diagramme und Pfad des anderen Fußes zeigen; die dieses Fußes bleiben im Vergleich</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="229"/>
        <source>Report (PDF)…</source>
        <translation>Befund (PDF)…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="229"/>
        <source>Export the gait report as PDF</source>
        <translation>Den Gangbefund als PDF exportieren</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="232"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="232"/>
        <source>Export the stride table and the summary as CSV</source>
        <translation>Doppelschritt-Tabelle und Zusammenfassung als CSV exportieren</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="233"/>
        <source>BIDS…</source>
        <translation>BIDS…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="233"/>
        <source>Export the raw recording as a BIDS motion dataset</source>
        <translation>Die Rohaufzeichnung als BIDS-Motion-Datensatz exportieren</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="257"/>
        <source>Follow</source>
        <translation>Folgen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="258"/>
        <source>PNG…</source>
        <translation>PNG…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="259"/>
        <source>Save the 3D view as a PNG image</source>
        <translation>Die 3D-Ansicht als PNG-Bild speichern</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="261"/>
        <source>Save the 3D view</source>
        <translation>3D-Ansicht speichern</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="261"/>
        <source>PNG image (*.png)</source>
        <translation>PNG-Bild (*.png)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="262"/>
        <source>Could not save %1</source>
        <translation>%1 konnte nicht gespeichert werden</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="318"/>
        <source>The analysis was not stored in the workspace: %1</source>
        <translation>Die Analyse wurde nicht im Arbeitsbereich gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="336"/>
        <source>the model&apos;s general constant</source>
        <translation>der allgemeinen Konstante des Modells</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="345"/>
        <source>the patient&apos;s speed regression (fitted %1)</source>
        <translation>der Geschwindigkeitsregression des Patienten (bestimmt am %1)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="346"/>
        <source>the patient&apos;s constant K = %1 (fitted %2)</source>
        <translation>der Konstante des Patienten K = %1 (bestimmt am %2)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="351"/>
        <source> — fitted by algorithm %1, this is %2: fit it again</source>
        <translation> — angepasst mit Algorithmus %1, dies ist %2: bitte neu anpassen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="353"/>
        <source> — fitted by an earlier algorithm (not recorded), this is %1: fit it again</source>
        <translation> — angepasst mit einem früheren Algorithmus (nicht erfasst), dies ist %1: bitte neu anpassen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="375"/>
        <source>%1 &lt;b&gt;%2&lt;/b&gt; steps/min</source>
        <translation>%1 &lt;b&gt;%2&lt;/b&gt; Schritte/min</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/review_page.cpp" line="385"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 strides (%3 in the summary) in %n walking bout(s)</source>
        <translation>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %2 Doppelschritte (%3 in der Zusammenfassung) in %n Gehabschnitt</numerusform>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %2 Doppelschritte (%3 in der Zusammenfassung) in %n Gehabschnitten</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="391"/>
        <source>Stride length: %1, with %2.</source>
        <translation>Doppelschrittlänge: %1, mit %2.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="394"/>
        <source>Turns (El-Gohary et al. 2014): %1.</source>
        <translation>Drehungen (El-Gohary et al. 2014): %1.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="398"/>
        <source>Warning: %1</source>
        <translation>Warnung: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="400"/>
        <source>Events from %1. The gait-cycle plots and 3D path are for foot sensors; the raw signals are in the Signals tab.</source>
        <translation>Ereignisse aus %1. Die Gangzyklusdiagramme und der 3D-Pfad gelten für Fußsensoren; die Rohsignale stehen im Register Signale.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="408"/>
        <source>initial contact</source>
        <translation>Initialkontakt</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="408"/>
        <source>final contact</source>
        <translation>Endkontakt</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="454"/>
        <source>Show the left foot</source>
        <translation>Linken Fuß zeigen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="455"/>
        <source>Show the right foot</source>
        <translation>Rechten Fuß zeigen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="512"/>
        <source>open a shank, thigh or lower-back recording first (a foot sensor measures its strides)</source>
        <translation>zuerst eine Aufnahme von Unterschenkel, Oberschenkel oder unterem Rücken öffnen (ein Fußsensor misst seine Doppelschritte selbst)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="532"/>
        <source>choose the patient first: the constant is stored with them</source>
        <translation>zuerst den Patienten wählen: die Konstante wird bei ihm gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="556"/>
        <source>K = %1 from %2 %3 over %4 m, stored with the patient</source>
        <translation>K = %1 aus %2 %3 über %4 m, beim Patienten gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="559"/>
        <source>steps</source>
        <translation>Schritten</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="559"/>
        <source>strides</source>
        <translation>Doppelschritten</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="569"/>
        <source>choose the patient first: the regression is stored with them</source>
        <translation>zuerst den Patienten wählen: die Regression wird bei ihm gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="584"/>
        <source>%1 is a %2 recording, this one %3</source>
        <translation>%1 ist eine %2-Aufzeichnung, diese %3</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="592"/>
        <source>three or more walks at different paces (this one and two others)</source>
        <translation>drei oder mehr Gehstrecken in verschiedenen Tempi (diese und zwei weitere)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="596"/>
        <source>a distance for each walk</source>
        <translation>eine Strecke für jede Gehstrecke</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="603"/>
        <source>this recording</source>
        <translation>diese Aufzeichnung</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="627"/>
        <source>L = %1 V + %2 m (r² %3) from %4 walks, stored with the patient</source>
        <translation>L = %1 V + %2 m (r² %3) aus %4 Gehstrecken, beim Patienten gespeichert</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="638"/>
        <source>The same sensor&apos;s walks at other paces</source>
        <translation>Die Gehstrecken desselben Sensors in anderen Tempi</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="642"/>
        <location filename="../ui/review_page.cpp" line="665"/>
        <source>Speed calibration</source>
        <translation>Geschwindigkeitskalibrierung</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="644"/>
        <source>Distance of each walk between its first and its last initial contact (m):</source>
        <translation>Strecke jeder Gehstrecke zwischen ihrem ersten und letzten Initialkontakt (m):</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="646"/>
        <source>This recording</source>
        <translation>Diese Aufzeichnung</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="665"/>
        <source>No regression was stored: %1</source>
        <translation>Keine Regression gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="671"/>
        <source>open the shank recording first: the thigh goes with the same leg&apos;s shank</source>
        <translation>zuerst die Unterschenkelaufnahme öffnen: der Oberschenkel gehört zum Unterschenkel desselben Beins</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="692"/>
        <source>Thigh recording %1 added: double-segment stride length</source>
        <translation>Oberschenkelaufnahme %1 hinzugefügt: Doppelschrittlänge aus zwei Segmenten</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="698"/>
        <source>The same leg&apos;s thigh recording</source>
        <translation>Die Oberschenkelaufnahme desselben Beins</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="639"/>
        <location filename="../ui/review_page.cpp" line="698"/>
        <location filename="../ui/review_page.cpp" line="1044"/>
        <source>Recording (*.csv)</source>
        <translation>Aufnahme (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="702"/>
        <source>Thigh sensor</source>
        <translation>Oberschenkelsensor</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="702"/>
        <source>The thigh recording was not used: %1</source>
        <translation>Die Oberschenkelaufnahme wurde nicht verwendet: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="709"/>
        <location filename="../ui/review_page.cpp" line="714"/>
        <source>Personal K</source>
        <translation>Persönliches K</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="709"/>
        <source>Distance walked between the first and the last heel strike of this recording (m):</source>
        <translation>Gehstrecke zwischen dem ersten und dem letzten Fersenauftritt dieser Aufnahme (m):</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="714"/>
        <source>No constant was stored: %1</source>
        <translation>Keine Konstante gespeichert: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="747"/>
        <source>Analysing %1 min of walking…</source>
        <translation>Analyse von %1 min Gehen…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="747"/>
        <source>Cancel</source>
        <translation>Abbrechen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="799"/>
        <source>Angular rate</source>
        <translation>Drehrate</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="799"/>
        <location filename="../ui/review_page.cpp" line="893"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="800"/>
        <source>Specific force</source>
        <translation>Spezifische Kraft</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="800"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="805"/>
        <source>&lt;b&gt;%1&lt;/b&gt; — %2 samples at %3 Hz, %4 s; %5 repeated timestamps, %6 gaps, %7 short holes</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; — %2 Messwerte mit %3 Hz, %4 s; %5 wiederholte Zeitstempel, %6 Lücken, %7 kurze Aussetzer</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="772"/>
        <source>nominal gains of the recording</source>
        <translation>Nennverstärkungen der Aufnahme</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="474"/>
        <source>No gait analysis: %1</source>
        <translation>Keine Ganganalyse: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="813"/>
        <source>calibration: %1</source>
        <translation>Kalibrierung: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="891"/>
        <source>heel strike</source>
        <translation>Fersenaufsatz</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="891"/>
        <source>toe-off</source>
        <translation>Zehenablösung</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="892"/>
        <source>Foot pitch</source>
        <translation>Nickwinkel des Fußes</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="892"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="893"/>
        <source>Pitch rate</source>
        <translation>Nickrate</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="925"/>
        <source> (CV %1 %)</source>
        <translation> (VK %1 %)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="935"/>
        <source>paced at &lt;b&gt;%1&lt;/b&gt; steps/min (%2 strides/min), walked at %3</source>
        <translation>Takt &lt;b&gt;%1&lt;/b&gt; Schritte/min (%2 Doppelschritte/min), gegangen mit %3</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="946"/>
        <source>; %1 events moved, %2 strides excluded by you</source>
        <translation>; %1 Ereignisse verschoben, %2 Doppelschritte von Ihnen ausgeschlossen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="956"/>
        <source>%1 strides (%2 in the summary)%3</source>
        <translation>%1 Doppelschritte (%2 in der Zusammenfassung)%3</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="981"/>
        <source>open one foot&apos;s recording first: the other foot&apos;s is compared with it</source>
        <translation>zuerst die Aufnahme eines Fußes öffnen: die des anderen Fußes wird mit ihr verglichen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="913"/>
        <source>right foot (triangles)</source>
        <translation>rechter Fuß (Dreiecke)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="239"/>
        <source>3D path (colour: speed; grid %1 m)</source>
        <translation>3D-Bahn (Farbe: Geschwindigkeit; Raster %1 m)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="913"/>
        <source>left foot (triangles)</source>
        <translation>linker Fuß (Dreiecke)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="951"/>
        <source>&lt;b&gt;Left foot&lt;/b&gt;</source>
        <translation>&lt;b&gt;Linker Fuß&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="951"/>
        <source>&lt;b&gt;Right foot&lt;/b&gt;</source>
        <translation>&lt;b&gt;Rechter Fuß&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="964"/>
        <source>The other foot&apos;s recording %1 added: left-right symmetry, step time and double support</source>
        <translation>Aufnahme des anderen Fußes %1 hinzugefügt: Links-rechts-Symmetrie, Schrittzeit und Doppelstandphase</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="967"/>
        <source>The other foot&apos;s recording %1 added: left-right symmetry of the means (the feet do not keep one rhythm: no step time or double support)</source>
        <translation>Aufnahme des anderen Fußes %1 hinzugefügt: Links-rechts-Symmetrie der Mittelwerte (die Füße halten keinen gemeinsamen Rhythmus: keine Schrittzeit, keine Doppelstandphase)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="971"/>
        <source>The other foot&apos;s recording %1 added: left-right symmetry of the means (the two recordings are not on one clock: no step time or double support)</source>
        <translation>Aufnahme des anderen Fußes %1 hinzugefügt: Links-rechts-Symmetrie der Mittelwerte (die beiden Aufnahmen laufen nicht auf einer Uhr: keine Schrittzeit, keine Doppelstandphase)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="991"/>
        <source>%1 is a %2 recording; the other foot&apos;s (%3) is needed</source>
        <translation>%1 ist eine %2-Aufnahme; die des anderen Fußes (%3) wird gebraucht</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1020"/>
        <source>add the other foot&apos;s recording first</source>
        <translation>zuerst die Aufnahme des anderen Fußes hinzufügen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1038"/>
        <source>Showing %1; %2 is compared with it</source>
        <translation>%1 wird gezeigt; %2 wird damit verglichen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1043"/>
        <source>The other foot&apos;s recording of this walk</source>
        <translation>Die Aufnahme des anderen Fußes dieses Gangs</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1048"/>
        <source>Other foot</source>
        <translation>Anderer Fuß</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1048"/>
        <source>The other foot&apos;s recording was not used: %1</source>
        <translation>Die Aufnahme des anderen Fußes wurde nicht verwendet: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1055"/>
        <source>&lt;b&gt;Left / right&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Links / rechts&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1091"/>
        <source>select a stride first</source>
        <translation>zuerst einen Doppelschritt wählen</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1097"/>
        <source>this stride has no such event</source>
        <translation>dieser Doppelschritt hat dieses Ereignis nicht</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1141"/>
        <source>no analysis to report</source>
        <translation>keine Analyse für einen Befund</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1161"/>
        <source>no analysis to export</source>
        <translation>keine Analyse zum Exportieren</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1183"/>
        <source>no recording open</source>
        <translation>keine Aufnahme geöffnet</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1198"/>
        <source>Export the report</source>
        <translation>Befund exportieren</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1198"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1202"/>
        <source>Report</source>
        <translation>Befund</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1202"/>
        <source>The report could not be written: %1</source>
        <translation>Der Befund konnte nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1204"/>
        <source>Report written to %1</source>
        <translation>Befund geschrieben nach %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1209"/>
        <source>Export the stride table</source>
        <translation>Doppelschritt-Tabelle exportieren</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1209"/>
        <source>CSV (*.csv)</source>
        <translation>CSV (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1213"/>
        <source>CSV</source>
        <translation>CSV</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1213"/>
        <source>The CSV files could not be written: %1</source>
        <translation>Die CSV-Dateien konnten nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1215"/>
        <source>Stride table and summary written beside %1</source>
        <translation>Doppelschritt-Tabelle und Zusammenfassung neben %1 geschrieben</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1220"/>
        <source>BIDS dataset folder</source>
        <translation>Ordner des BIDS-Datensatzes</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1223"/>
        <location filename="../ui/review_page.cpp" line="1228"/>
        <source>BIDS</source>
        <translation>BIDS</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1223"/>
        <source>Subject label (letters and digits):</source>
        <translation>Probandenkennung (Buchstaben und Ziffern):</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1228"/>
        <source>The BIDS files could not be written: %1</source>
        <translation>Die BIDS-Dateien konnten nicht geschrieben werden: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1230"/>
        <source>BIDS motion files written to %1</source>
        <translation>BIDS-Motion-Dateien geschrieben nach %1</translation>
    </message>
</context>
<context>
    <name>passo::ReviewSession</name>
    <message>
        <location filename="../ui/review_session.cpp" line="85"/>
        <source>move heel strike of stride %1 to %2 s</source>
        <translation>Fersenaufsatz von Doppelschritt %1 auf %2 s verschieben</translation>
    </message>
    <message>
        <location filename="../ui/review_session.cpp" line="86"/>
        <source>move toe-off of stride %1 to %2 s</source>
        <translation>Zehenablösung von Doppelschritt %1 auf %2 s verschieben</translation>
    </message>
    <message>
        <location filename="../ui/review_session.cpp" line="100"/>
        <source>exclude stride %1</source>
        <translation>Doppelschritt %1 ausschließen</translation>
    </message>
    <message>
        <location filename="../ui/review_session.cpp" line="100"/>
        <source>include stride %1</source>
        <translation>Doppelschritt %1 einschließen</translation>
    </message>
</context>
<context>
    <name>passo::SegmentStrideTableModel</name>
    <message>
        <location filename="../ui/segment_stride_table_model.cpp" line="65"/>
        <source>Flags</source>
        <translation>Markierungen</translation>
    </message>
</context>
<context>
    <name>passo::SignalChart</name>
    <message>
        <location filename="../ui/signal_chart.cpp" line="26"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
</context>
<context>
    <name>passo::StreamPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="75"/>
        <source>Skip: the device is factory-calibrated</source>
        <translation>Überspringen: das Gerät ist werkskalibriert</translation>
    </message>
</context>
<context>
    <name>passo::StrideTableModel</name>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="76"/>
        <source>no</source>
        <translation>nein</translation>
    </message>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="76"/>
        <source>yes</source>
        <translation>ja</translation>
    </message>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="89"/>
        <source>Flags</source>
        <translation>Markierungen</translation>
    </message>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="90"/>
        <source>In summary</source>
        <translation>In der Zusammenfassung</translation>
    </message>
</context>
<context>
    <name>passo::StrideTrendChart</name>
    <message>
        <location filename="../ui/stride_trend_chart.cpp" line="20"/>
        <source>Stride parameters over the walk</source>
        <translation>Doppelschrittparameter im Verlauf</translation>
    </message>
    <message>
        <location filename="../ui/stride_trend_chart.cpp" line="100"/>
        <source>Time (s)</source>
        <translation>Zeit (s)</translation>
    </message>
    <message>
        <location filename="../ui/stride_trend_chart.cpp" line="104"/>
        <source>m, m/s, s</source>
        <translation>m, m/s, s</translation>
    </message>
</context>
<context>
    <name>passo::VisitsView</name>
    <message>
        <location filename="../ui/visits_view.cpp" line="107"/>
        <source>Key parameters over the visits</source>
        <translation>Wichtige Parameter über die Besuche</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="111"/>
        <source>Left / right symmetry index over the visits (%: + the left greater, 0 symmetric)</source>
        <translation>Symmetrieindex links / rechts über die Besuche (%: + links größer, 0 symmetrisch)</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="180"/>
        <source>SI (%)</source>
        <translation>SI (%)</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="200"/>
        <source>symmetric</source>
        <translation>symmetrisch</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="212"/>
        <source>Date</source>
        <translation>Datum</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="212"/>
        <source>Protocol</source>
        <translation>Protokoll</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="214"/>
        <source>%1, left / right (SI %)</source>
        <translation>%1, links / rechts (SI %)</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="215"/>
        <source>Algorithm</source>
        <translation>Algorithmus</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="54"/>
        <source>Visit</source>
        <translation>Besuch</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="151"/>
        <source>m, m/s, s</source>
        <translation>m, m/s, s</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="228"/>
        <source>not analysed</source>
        <translation>nicht analysiert</translation>
    </message>
</context>
</TS>

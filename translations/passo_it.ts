<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="it_IT" sourcelanguage="en">
<context>
    <name>CoreText</name>
    <message>
        <location filename="../ui/report/core_text.cpp" line="25"/>
        <source>the swings do not rotate mostly about one axis: is the sensor firmly on the foot?</source>
        <translation>le oscillazioni non ruotano soprattutto attorno a un asse: il sensore è ben fissato al piede?</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="28"/>
        <source>%n gap(s) over %1 s in the recording: no stride is measured across a gap; %2 m of the distance walked is their time at the walk&apos;s mean speed</source>
        <translation>
            <numerusform>%n interruzione di oltre %1 s nella registrazione: nessun ciclo è misurato attraverso un&apos;interruzione; %2 m della distanza percorsa sono la sua durata alla velocità media del cammino</numerusform>
            <numerusform>%n interruzioni di oltre %1 s nella registrazione: nessun ciclo è misurato attraverso un&apos;interruzione; %2 m della distanza percorsa sono la loro durata alla velocità media del cammino</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="33"/>
        <source>%n gap(s) over %1 s in the recording: no stride is measured across a gap</source>
        <translation>
            <numerusform>%n interruzione di oltre %1 s nella registrazione: nessun ciclo è misurato attraverso un&apos;interruzione</numerusform>
            <numerusform>%n interruzioni di oltre %1 s nella registrazione: nessun ciclo è misurato attraverso un&apos;interruzione</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="35"/>
        <source>%n short hole(s) in the recording (under %1 s: lost samples) integrated across</source>
        <translation>
            <numerusform>%n breve lacuna nella registrazione (sotto %1 s: campioni persi), integrata</numerusform>
            <numerusform>%n brevi lacune nella registrazione (sotto %1 s: campioni persi), integrate</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="38"/>
        <source>%n stride(s) lost samples for over %1 s: left out of the summary (their lengths are off by centimetres)</source>
        <translation>
            <numerusform>%n ciclo ha perso campioni per oltre %1 s: escluso dal riepilogo (la sua lunghezza è errata di centimetri)</numerusform>
            <numerusform>%n cicli hanno perso campioni per oltre %1 s: esclusi dal riepilogo (la loro lunghezza è errata di centimetri)</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="43"/>
        <source>%n short hole(s) in the recording (under %1 s: lost samples) bridged</source>
        <translation>
            <numerusform>%n breve lacuna nella registrazione (sotto %1 s: campioni persi), colmata</numerusform>
            <numerusform>%n brevi lacune nella registrazione (sotto %1 s: campioni persi), colmate</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="45"/>
        <source>gap of %1 s at %2 s: walking bouts end there</source>
        <translation>interruzione di %1 s a %2 s: lì terminano i tratti di cammino</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="47"/>
        <source>the accelerometer reads %1 g at rest, not 1 g: its calibration is off (stride lengths may be off by as much): calibrate the unit</source>
        <translation>l&apos;accelerometro legge %1 g a riposo, non 1 g: la sua calibrazione è errata (le lunghezze dei cicli possono esserlo altrettanto): calibrate l&apos;unità</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="52"/>
        <source>%n stride(s) with a sensor axis at its limit (saturated): left out of the summary; this walk needs a sensor with a wider range</source>
        <translation>
            <numerusform>%n ciclo con un asse del sensore al suo limite (saturato): escluso dal riepilogo; questo cammino richiede un sensore con una portata maggiore</numerusform>
            <numerusform>%n cicli con un asse del sensore al suo limite (saturati): esclusi dal riepilogo; questo cammino richiede un sensore con una portata maggiore</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="57"/>
        <source>no stride qualifies for the summary (all are partial, turns or low quality)</source>
        <translation>nessun ciclo è idoneo per il riepilogo (tutti parziali, in curva o di bassa qualità)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="60"/>
        <source>the magnetometer has no calibration (its nominal gain only, no hard- and soft-iron correction): heading from the gyro only; calibrate it (the magnetometer rotation) to have the heading from it</source>
        <translation>il magnetometro non è calibrato (solo il guadagno nominale, nessuna correzione hard e soft iron): direzione dal solo giroscopio; calibratelo (la rotazione del magnetometro) per avere la direzione da esso</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="66"/>
        <source>the magnetic field was disturbed at most stances: heading from the gyro only</source>
        <translation>il campo magnetico era disturbato nella maggior parte degli appoggi: direzione dal solo giroscopio</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="69"/>
        <source>stride length from the general constant K = 1, not validated for a shank alone (13 % long on the simulated leg): fit the patient&apos;s K on a walk of known distance, or add the thigh sensor</source>
        <translation>lunghezza del ciclo dalla costante generale K = 1, non validata per la sola gamba (13 % più lunga sulla gamba simulata): stimate la K del paziente su un cammino di distanza nota, o aggiungete il sensore della coscia</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="74"/>
        <source>no stride length: the pendulum model needs the leg length (or the body height)</source>
        <translation>nessuna lunghezza del ciclo: il modello a pendolo richiede la lunghezza della gamba (o la statura)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="77"/>
        <source>the sensor stands still for %1 % of each gait cycle, as a foot does through its foot-flat, where a shank turns through its stance: is the sensor on the foot (analyse it as foot_%2)?</source>
        <translation>il sensore resta fermo per il %1 % di ogni ciclo del passo, come un piede durante l&apos;appoggio completo, mentre una gamba ruota durante l&apos;appoggio: il sensore è sul piede (analizzatelo come foot_%2)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="82"/>
        <source>the sensor stands still for %1 % of each gait cycle, as a foot does through its foot-flat, where a thigh turns through its stance: is the sensor on the foot (analyse it as foot_%2)?</source>
        <translation>il sensore resta fermo per il %1 % di ogni ciclo del passo, come un piede durante l&apos;appoggio completo, mentre una coscia ruota durante l&apos;appoggio: il sensore è sul piede (analizzatelo come foot_%2)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="87"/>
        <source>no stride length: the inverted pendulum needs the sensor&apos;s height (leg length)</source>
        <translation>nessuna lunghezza del ciclo: il pendolo inverso richiede l&apos;altezza del sensore (lunghezza della gamba)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="90"/>
        <source>no stride length: the peak-to-peak model needs the person&apos;s constant K</source>
        <translation>nessuna lunghezza del ciclo: il modello picco-picco richiede la costante K della persona</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="92"/>
        <source>%1:%2: the last line is incomplete (file cut off?) and was ignored</source>
        <translation>%1:%2: l&apos;ultima riga è incompleta (file troncato?) ed è stata ignorata</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="94"/>
        <source>%n sample(s) of &apos;%1&apos; with empty or NaN cells left out (lost samples: holes in the timing)</source>
        <translation>
            <numerusform>%n campione di &apos;%1&apos; con celle vuote o NaN escluso (campioni persi: lacune nei tempi)</numerusform>
            <numerusform>%n campioni di &apos;%1&apos; con celle vuote o NaN esclusi (campioni persi: lacune nei tempi)</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="100"/>
        <source>the gyroscope reads up to %1 deg/s, beyond what any gyroscope measures (4000 deg/s): are its units right (deg/s written as rad/s)?</source>
        <translation>il giroscopio legge fino a %1 deg/s, oltre ciò che qualsiasi giroscopio misura (4000 deg/s): le sue unità sono giuste (deg/s scritti come rad/s)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="105"/>
        <source>the header declares %1 Hz but the timestamps are %2 s apart (%3 Hz): is time_s in milliseconds or microseconds?</source>
        <translation>l&apos;intestazione dichiara %1 Hz ma i tempi distano %2 s (%3 Hz): time_s è in millisecondi o microsecondi?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="110"/>
        <source>the header declares %1 Hz but the timestamps are %2 s apart (%3 Hz): is the header&apos;s sample rate right?</source>
        <translation>l&apos;intestazione dichiara %1 Hz ma i tempi distano %2 s (%3 Hz): la frequenza di campionamento dell&apos;intestazione è giusta?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="116"/>
        <source>the samples are %1 s apart (%2 Hz): gait analysis needs 10 Hz at least (is time_s in milliseconds or microseconds?)</source>
        <translation>i campioni distano %1 s (%2 Hz): l&apos;analisi del cammino richiede almeno 10 Hz (time_s è in millisecondi o microsecondi?)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="121"/>
        <source>the recording is too short to analyse: %1 s (at least %2 s)</source>
        <translation>la registrazione è troppo breve per essere analizzata: %1 s (almeno %2 s)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="123"/>
        <source>too short to analyse: %1 s (at least 3 s of walking)</source>
        <translation>troppo breve per essere analizzata: %1 s (almeno 3 s di cammino)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="125"/>
        <source>no walking found: the foot never left the ground (only standing?)</source>
        <translation>nessun cammino trovato: il piede non ha mai lasciato il suolo (solo in piedi?)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="127"/>
        <source>no walking found: the foot never left the ground, and the gyroscope never turns faster than %1 deg/s while the accelerometer shows movement: are its units right (rad/s written as deg/s)?</source>
        <translation>nessun cammino trovato: il piede non ha mai lasciato il suolo, e il giroscopio non ruota mai più veloce di %1 deg/s mentre l&apos;accelerometro mostra movimento: le sue unità sono giuste (rad/s scritti come deg/s)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="132"/>
        <source>the sensor stands still for only %1 % of each gait cycle, where a foot stands still through its foot-flat (20-30 %): is the sensor on the thigh or the shank (analyse it with that placement), or has this gait no foot-flat to measure strides from?</source>
        <translation>il sensore resta fermo solo per il %1 % di ogni ciclo del passo, dove un piede resta fermo durante l&apos;appoggio completo (20-30 %): il sensore è sulla coscia o sulla gamba (analizzatelo con quella posizione), o questo cammino non ha un appoggio completo da cui misurare i cicli?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="139"/>
        <source>no valid stride: a sensor axis was at its limit (saturated) in %1 of %2 swings, so they cannot be tracked: this walk needs a sensor with a wider range</source>
        <translation>nessun ciclo valido: un asse del sensore era al suo limite (saturato) in %1 di %2 oscillazioni, che quindi non si possono seguire: questo cammino richiede un sensore con una portata maggiore</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="144"/>
        <source>no valid stride found in %1 stance-to-stance movements: is the sensor on a foot, and did the patient walk?</source>
        <translation>nessun ciclo valido trovato in %1 movimenti da appoggio ad appoggio: il sensore è su un piede, e il paziente ha camminato?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="149"/>
        <source>no valid stride found in %1 stance-to-stance movements, and the gyroscope never turns faster than %2 deg/s while the accelerometer shows movement: are its units right (rad/s written as deg/s)?</source>
        <translation>nessun ciclo valido trovato in %1 movimenti da appoggio ad appoggio, e il giroscopio non ruota mai più veloce di %2 deg/s mentre l&apos;accelerometro mostra movimento: le sue unità sono giuste (rad/s scritti come deg/s)?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="155"/>
        <source>no valid stride found in %1 stance-to-stance movements: the gyroscope&apos;s axes do not seem to be the accelerometer&apos;s: read as %2, the movements come to rest at the next stance (%3 m/s left, %4 m/s as recorded): check how the device or its export maps the gyroscope&apos;s axes</source>
        <translation>nessun ciclo valido trovato in %1 movimenti da appoggio ad appoggio: gli assi del giroscopio non sembrano quelli dell&apos;accelerometro: letti come %2, i movimenti tornano a fermarsi all&apos;appoggio successivo (%3 m/s residui, %4 m/s come registrati): verificare come il dispositivo o la sua esportazione assegna gli assi del giroscopio</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="161"/>
        <source>the movements between the still moments do not rotate about one axis as a foot&apos;s swings do (%1 % about the main axis): is the sensor on a foot?</source>
        <translation>i movimenti tra i momenti di quiete non ruotano attorno a un asse come le oscillazioni di un piede (%1 % attorno all&apos;asse principale): il sensore è su un piede?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="166"/>
        <source>the foot never stands still: the gyroscope never reads under %1 deg/s, where a sensor at rest reads about 0: are the columns right (the accelerometer&apos;s in the gyroscope&apos;s?), or its bias?</source>
        <translation>il piede non resta mai fermo: il giroscopio non legge mai meno di %1 deg/s, dove un sensore a riposo legge circa 0: le colonne sono giuste (quelle dell&apos;accelerometro al posto di quelle del giroscopio?), o il suo offset?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="171"/>
        <source>the foot never stands still: no zero-velocity period (is the sensor on a foot?)</source>
        <translation>il piede non resta mai fermo: nessun periodo a velocità nulla (il sensore è su un piede?)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="174"/>
        <source>the accelerometer reads %1 g (%2 m/s^2) while the gyroscope shows the sensor at rest, where it must read 1 g: are the recording&apos;s units or its calibration right?</source>
        <translation>l&apos;accelerometro legge %1 g (%2 m/s^2) mentre il giroscopio mostra il sensore a riposo, dove deve leggere 1 g: le unità della registrazione o la sua calibrazione sono giuste?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="179"/>
        <source>does not move like a lower back: its angular rate reaches %1 deg/s (99th percentile; a trunk turns below %2 deg/s): is the sensor on a foot or a leg?</source>
        <translation>non si muove come una zona lombare: la sua velocità angolare raggiunge %1 deg/s (99° percentile; un tronco ruota sotto %2 deg/s): il sensore è su un piede o su una gamba?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="184"/>
        <source>no walking found: no %1 steps in a row (a lower-back sensor shows a loading peak at each heel strike)</source>
        <translation>nessun cammino trovato: nessuna sequenza di %1 passi (un sensore lombare mostra un picco di carico a ogni contatto del tallone)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="189"/>
        <source>does not move like a shank: %1 % of its rotation is about the vertical, as a trunk turns (a leg swings about a horizontal axis): is the sensor on the lower back?</source>
        <translation>non si muove come una gamba: il %1 % della sua rotazione è attorno alla verticale, come ruota un tronco (una gamba oscilla attorno a un asse orizzontale): il sensore è sulla zona lombare?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="195"/>
        <source>does not move like a thigh: %1 % of its rotation is about the vertical, as a trunk turns (a leg swings about a horizontal axis): is the sensor on the lower back?</source>
        <translation>non si muove come una coscia: il %1 % della sua rotazione è attorno alla verticale, come ruota un tronco (una gamba oscilla attorno a un asse orizzontale): il sensore è sulla zona lombare?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="201"/>
        <source>does not move like a shank: only %1 % of its rotation is about one axis (a leg&apos;s swing is): is the sensor on the leg?</source>
        <translation>non si muove come una gamba: solo il %1 % della sua rotazione è attorno a un asse (come l&apos;oscillazione di una gamba): il sensore è sulla gamba?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="206"/>
        <source>does not move like a thigh: only %1 % of its rotation is about one axis (a leg&apos;s swing is): is the sensor on the leg?</source>
        <translation>non si muove come una coscia: solo il %1 % della sua rotazione è attorno a un asse (come l&apos;oscillazione di una gamba): il sensore è sulla gamba?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="211"/>
        <source>no walking found: fewer than three swings in a row (a sensor on the shank shows one fast sagittal rotation at each swing)</source>
        <translation>nessun cammino trovato: meno di tre oscillazioni di seguito (un sensore sulla gamba mostra una rotazione sagittale rapida a ogni oscillazione)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="216"/>
        <source>no walking found: fewer than three swings in a row (a sensor on the thigh shows one fast sagittal rotation at each swing)</source>
        <translation>nessun cammino trovato: meno di tre oscillazioni di seguito (un sensore sulla coscia mostra una rotazione sagittale rapida a ogni oscillazione)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="222"/>
        <source>the pose at %1 s does not fit the calibration (|f| - g = %2 m/s^2): was the sensor still?</source>
        <translation>la posa a %1 s non concorda con la calibrazione (|f| - g = %2 m/s^2): il sensore era fermo?</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="226"/>
        <source>the gyro bias changed by %1 deg/s during the session: let the sensor warm up and calibrate again</source>
        <translation>l&apos;offset del giroscopio è cambiato di %1 deg/s durante la sessione: lasciate scaldare il sensore e calibrate di nuovo</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="231"/>
        <source>turns were found about some axes only: gain left at the nominal value</source>
        <translation>rotazioni trovate solo attorno ad alcuni assi: guadagno lasciato al valore nominale</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="233"/>
        <source>the magnetometer could not be aligned with the accelerometer (too few slow moments): headings may be off by the axes&apos; misalignment</source>
        <translation>non è stato possibile allineare il magnetometro con l&apos;accelerometro (troppo pochi momenti lenti): le direzioni possono essere sbagliate del disallineamento degli assi</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/core_text.cpp" line="238"/>
        <source>%n sample(s) were rejected as disturbed (most between %1 and %2 s): calibrate away from metal and electronics</source>
        <translation>
            <numerusform>%n campione è stato scartato perché disturbato (per lo più tra %1 e %2 s): calibrate lontano da metalli ed elettronica</numerusform>
            <numerusform>%n campioni sono stati scartati perché disturbati (per lo più tra %1 e %2 s): calibrate lontano da metalli ed elettronica</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="243"/>
        <source>not enough static poses: no pose with the %1 axis along gravity, and fewer than %2 distinct poses for a free-hand calibration (looked at %3 s, found %4 static poses of at least %5 s)</source>
        <translation>pose statiche insufficienti: nessuna posa con l&apos;asse %1 lungo la gravità, e meno di %2 pose distinte per una calibrazione a mano libera (esaminati %3 s, trovate %4 pose statiche di almeno %5 s)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="248"/>
        <source>free-hand calibration needs at least 9 static poses, found %1</source>
        <translation>la calibrazione a mano libera richiede almeno 9 pose statiche, trovate %1</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="250"/>
        <source>the gyro was never still long enough: %1 s of rest found in %2 s, at least %3 s needed</source>
        <translation>il giroscopio non è mai rimasto fermo abbastanza a lungo: %1 s di riposo trovati in %2 s, ne servono almeno %3 s</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="254"/>
        <source>the session has no magnetometer columns (mag_x, mag_y, mag_z)</source>
        <translation>la sessione non ha colonne del magnetometro (mag_x, mag_y, mag_z)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="256"/>
        <source>too few magnetometer samples for a calibration: %1, at least %2 needed</source>
        <translation>troppo pochi campioni del magnetometro per una calibrazione: %1, ne servono almeno %2</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="258"/>
        <source>the rotation covered only %1 % of the sphere (at least %2 % needed, %3 samples over %4 s): turn the sensor through every orientation and calibrate again</source>
        <translation>la rotazione ha coperto solo il %1 % della sfera (ne serve almeno il %2 %, %3 campioni in %4 s): ruotate il sensore in ogni orientamento e calibrate di nuovo</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="264"/>
        <source>the rotation stayed mostly in one plane (%1 s looked at): tilt the sensor through every orientation, not only about one axis</source>
        <translation>la rotazione è rimasta per lo più in un piano (%1 s esaminati): inclinate il sensore in ogni orientamento, non solo attorno a un asse</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="269"/>
        <source>the magnetometer never changed: no rotation in the session</source>
        <translation>il magnetometro non è mai cambiato: nessuna rotazione nella sessione</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="271"/>
        <source>the magnetometer samples do not lie on an ellipsoid</source>
        <translation>i campioni del magnetometro non giacciono su un ellissoide</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="273"/>
        <source>the moves between the poses do not turn the sensor about every axis (turn it over different edges between the poses)</source>
        <translation>i movimenti tra le pose non ruotano il sensore attorno a ogni asse (giratelo su spigoli diversi tra le pose)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="278"/>
        <source>the gyro&apos;s turns and the accelerometer&apos;s gravity disagree by %1 deg RMS over the %2 moves between the poses (at most %3): a pose not still, or an accelerometer calibrated from too few poses</source>
        <translation>le rotazioni del giroscopio e la gravità dell&apos;accelerometro differiscono di %1 deg RMS sui %2 movimenti tra le pose (al massimo %3): una posa non ferma, o un accelerometro calibrato da troppo poche pose</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="284"/>
        <source>%1 moves between still poses turned the sensor by 20 deg or more; %2 are needed (six faces alone give five: add the edges)</source>
        <translation>%1 movimenti tra pose ferme hanno ruotato il sensore di 20 deg o più; ne servono %2 (le sei facce da sole ne danno cinque: aggiungete gli spigoli)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="290"/>
        <source>sagittal angular rate: mid-swing peaks, contacts at the minima around them (Aminian et al. 2002; Salarian et al. 2004)</source>
        <translation>velocità angolare sagittale: picchi di metà oscillazione, contatti ai minimi attorno a essi (Aminian et al. 2002; Salarian et al. 2004)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="295"/>
        <source>vertical acceleration loading peaks (Zijlstra and Hof 2003; McCamley et al. 2012), turning the lateral weight transfers (Hof et al. 2005)</source>
        <translation>picchi di carico dell&apos;accelerazione verticale (Zijlstra e Hof 2003; McCamley et al. 2012), in curva i trasferimenti laterali del peso (Hof et al. 2005)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="299"/>
        <source>sagittal angular rate (rad/s)</source>
        <translation>velocità angolare sagittale (rad/s)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="300"/>
        <source>vertical acceleration (m/s^2)</source>
        <translation>accelerazione verticale (m/s^2)</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="302"/>
        <source>thigh pendulum (Miyazaki 1997), L = %1 m, K = %2</source>
        <translation>pendolo della coscia (Miyazaki 1997), L = %1 m, K = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="304"/>
        <source>leg pendulum over stance from the shank&apos;s excursion, L = %1 m, K = %2</source>
        <translation>pendolo della gamba in appoggio dall&apos;escursione della gamba, L = %1 m, K = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="306"/>
        <source>thigh and shank double segment (Aminian et al. 2002), thigh %1 m, shank %2 m, K = %3</source>
        <translation>doppio segmento coscia e gamba (Aminian et al. 2002), coscia %1 m, gamba %2 m, K = %3</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="310"/>
        <source>inverted pendulum (Zijlstra and Hof 2003), l = %1 m, K = %2</source>
        <translation>pendolo inverso (Zijlstra e Hof 2003), l = %1 m, K = %2</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="312"/>
        <source>peak-to-peak vertical acceleration (Fang et al. 2005), K = %1</source>
        <translation>accelerazione verticale picco-picco (Fang et al. 2005), K = %1</translation>
    </message>
    <message>
        <location filename="../ui/report/core_text.cpp" line="314"/>
        <source>personal speed regression L = %1 V + %2 m (the seed&apos;s walking-speed calibration), from each stride&apos;s time</source>
        <translation>regressione personale sulla velocità L = %1 V + %2 m (la calibrazione della velocità di cammino della lezione), dalla durata di ogni ciclo</translation>
    </message>
</context>
<context>
    <name>ReportLabels</name>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="12"/>
        <source>right foot</source>
        <translation>piede destro</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="13"/>
        <source>left foot</source>
        <translation>piede sinistro</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="14"/>
        <source>right shank</source>
        <translation>gamba destra</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="15"/>
        <source>left shank</source>
        <translation>gamba sinistra</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="16"/>
        <source>right thigh</source>
        <translation>coscia destra</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="17"/>
        <source>left thigh</source>
        <translation>coscia sinistra</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="18"/>
        <source>lower back</source>
        <translation>zona lombare</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="23"/>
        <source>10 m walk</source>
        <translation>cammino di 10 m</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="24"/>
        <source>2-minute walk</source>
        <translation>cammino di 2 minuti</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="25"/>
        <source>6-minute walk</source>
        <translation>cammino di 6 minuti</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="26"/>
        <source>Timed Up and Go</source>
        <translation>Timed Up and Go</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="27"/>
        <source>free walk</source>
        <translation>cammino libero</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="28"/>
        <source>treadmill</source>
        <translation>tapis roulant</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="33"/>
        <source>Stride</source>
        <translation>Ciclo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="34"/>
        <source>Heel strike</source>
        <translation>Contatto del tallone</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="35"/>
        <source>Toe-off</source>
        <translation>Distacco delle dita</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="36"/>
        <location filename="../ui/report/report_labels.cpp" line="37"/>
        <source>Stride length</source>
        <translation>Lunghezza del ciclo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="38"/>
        <location filename="../ui/report/report_labels.cpp" line="39"/>
        <source>Stride time</source>
        <translation>Durata del ciclo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="40"/>
        <source>Speed</source>
        <translation>Velocità</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="41"/>
        <source>Stance</source>
        <translation>Appoggio</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="42"/>
        <source>Swing</source>
        <translation>Oscillazione</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="43"/>
        <source>Step time</source>
        <translation>Durata del passo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="44"/>
        <source>Double support</source>
        <translation>Doppio appoggio</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="45"/>
        <source>Clearance</source>
        <translation>Altezza del piede</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="46"/>
        <source>Strike angle</source>
        <translation>Angolo al contatto</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="47"/>
        <source>Toe-off angle</source>
        <translation>Angolo al distacco</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="48"/>
        <source>Incline</source>
        <translation>Pendenza</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="49"/>
        <source>Turn</source>
        <translation>Rotazione</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="50"/>
        <location filename="../ui/report/report_labels.cpp" line="52"/>
        <source>Cadence</source>
        <translation>Cadenza</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="51"/>
        <source>Distance walked</source>
        <translation>Distanza percorsa</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="53"/>
        <source>Walking time</source>
        <translation>Tempo di cammino</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="54"/>
        <source>Side</source>
        <translation>Lato</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="59"/>
        <source>strides/min</source>
        <translation>cicli/min</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="60"/>
        <source>steps/min</source>
        <translation>passi/min</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="71"/>
        <source>partial</source>
        <translation>parziale</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="72"/>
        <source>turn</source>
        <translation>curva</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="73"/>
        <source>saturated</source>
        <translation>saturato</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="74"/>
        <source>low quality</source>
        <translation>bassa qualità</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="75"/>
        <source>backward</source>
        <translation>all&apos;indietro</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="76"/>
        <source>excluded</source>
        <translation>escluso</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="81"/>
        <source>Initial contact (s)</source>
        <translation>Contatto iniziale (s)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="82"/>
        <source>Final contact (s)</source>
        <translation>Contatto finale (s)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="92"/>
        <source>not measured: %1</source>
        <translation>non misurato: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="96"/>
        <source>%1 s, from the first way-point to the last (%2 way-points; %3 m walked)</source>
        <translation>%1 s, dal primo all&apos;ultimo punto di passaggio (%2 punti di passaggio; %3 m percorsi)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="100"/>
        <source>%1 s, from the first way-point to the last (%2 way-points)</source>
        <translation>%1 s, dal primo all&apos;ultimo punto di passaggio (%2 punti di passaggio)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="104"/>
        <source>; phases %1 s</source>
        <translation>; fasi %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="110"/>
        <source>%1 m/s, speed over the middle 10 m (10 m in %2 s; %3 m walked)</source>
        <translation>%1 m/s, velocità sui 10 m centrali (10 m in %2 s; %3 m percorsi)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="115"/>
        <source>%1 m, distance in %2 minutes (from the recording&apos;s start; %3 m/s on average)</source>
        <translation>%1 m, distanza in %2 minuti (dall&apos;inizio della registrazione; %3 m/s in media)</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/report_labels.cpp" line="124"/>
        <source>%n turn(s) of %1° or more, %2° in %3 s on average</source>
        <translation>
            <numerusform>%n rotazione di %1° o più, in media %2° in %3 s</numerusform>
            <numerusform>%n rotazioni di %1° o più, in media %2° in %3 s</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="134"/>
        <source>rise %1 s</source>
        <translation>alzata %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="135"/>
        <source>walk out %1 s</source>
        <translation>andata %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="136"/>
        <source>turn %1 s (%2°)</source>
        <translation>giro %1 s (%2°)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="137"/>
        <source>walk back %1 s</source>
        <translation>ritorno %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="138"/>
        <source>turn and sit %1 s</source>
        <translation>giro e seduta %1 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="147"/>
        <source>%1 %2 / %3 %4 (SI %5 %)</source>
        <translation>%1 %2 / %3 %4 (SI %5 %)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="155"/>
        <source>nominal gains of the recording (no calibration file)</source>
        <translation>guadagni nominali della registrazione (nessun file di calibrazione)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_labels.cpp" line="159"/>
        <source>the workspace&apos;s calibration of %1 (%2)</source>
        <translation>la calibrazione di %1 salvata nell&apos;archivio (%2)</translation>
    </message>
</context>
<context>
    <name>ReportPainter</name>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Parameter</source>
        <translation>Parametro</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Mean</source>
        <translation>Media</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>SD</source>
        <translation>DS</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>CV %</source>
        <translation>CV %</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Normal range ¹</source>
        <translation>Intervallo normale ¹</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="90"/>
        <source>Strides</source>
        <translation>Cicli</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="114"/>
        <source>within</source>
        <translation>entro</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="115"/>
        <source>outside</source>
        <translation>fuori</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="126"/>
        <source>Normal range: mean ± 1 SD of healthy adults of this age decade and sex, comfortable speed (%1).</source>
        <translation>Intervallo normale: media ± 1 DS di adulti sani di questa decade di età e sesso, velocità confortevole (%1).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="129"/>
        <source>No normative band: age and sex not given.</source>
        <translation>Nessun intervallo normativo: età e sesso non indicati.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Left / right</source>
        <translation>Sinistra / destra</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Left</source>
        <translation>Sinistra</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Right</source>
        <translation>Destra</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="136"/>
        <source>Symmetry index (%)</source>
        <translation>Indice di simmetria (%)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="169"/>
        <source>Passo %1, algorithm %2 — %3</source>
        <translation>Passo %1, algoritmo %2 — %3</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="172"/>
        <source>no patient</source>
        <translation>nessun paziente</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="174"/>
        <source>Page %1 of %2</source>
        <translation>Pagina %1 di %2</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="180"/>
        <source>%1 samples at %2 Hz, %3 s</source>
        <translation>%1 campioni a %2 Hz, %3 s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="182"/>
        <source>Gait assessment report</source>
        <translation>Referto di analisi del cammino</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="185"/>
        <source>female</source>
        <translation>femmina</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="185"/>
        <source>male</source>
        <translation>maschio</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="186"/>
        <source>%1 years</source>
        <translation>%1 anni</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="186"/>
        <location filename="../ui/report/report_painter.cpp" line="188"/>
        <location filename="../ui/report/report_painter.cpp" line="190"/>
        <source>not given</source>
        <translation>non indicato</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="188"/>
        <source>Patient</source>
        <translation>Paziente</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="189"/>
        <source>Age, sex</source>
        <translation>Età, sesso</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="190"/>
        <source>Session</source>
        <translation>Sessione</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="191"/>
        <source>Test protocol</source>
        <translation>Protocollo del test</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="192"/>
        <source>free walk</source>
        <translation>cammino libero</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="193"/>
        <source>Test result</source>
        <translation>Risultato del test</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="193"/>
        <source>none for this protocol</source>
        <translation>nessuno per questo protocollo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="195"/>
        <source>Sensor placement</source>
        <translation>Posizione del sensore</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="195"/>
        <source>right foot (assumed: the recording does not say)</source>
        <translation>piede destro (presunto: la registrazione non lo dice)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="197"/>
        <source>Recording</source>
        <translation>Registrazione</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="204"/>
        <source>Calibration</source>
        <translation>Calibrazione</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="205"/>
        <source>Clinician</source>
        <translation>Clinico</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="282"/>
        <source>Reviewed by: %1, ____________________</source>
        <translation>Revisionato da: %1, ____________________</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="353"/>
        <source>The patient&apos;s visits</source>
        <translation>Le visite del paziente</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="356"/>
        <source>Each visit&apos;s analysis as stored in the workspace (as the clinician left it); this report&apos;s in bold. SI: the left / right symmetry index (Robinson et al. 1987), where both feet or the lower back&apos;s steps by side were measured.</source>
        <translation>L&apos;analisi di ogni visita com&apos;è conservata nell&apos;archivio (come l&apos;ha lasciata il clinico); quella di questo referto in grassetto. IS: l&apos;indice di simmetria sinistra / destra (Robinson et al. 1987), dove sono stati misurati entrambi i piedi o i passi per lato della zona lombare.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="362"/>
        <source>This report&apos;s walk is not one of the workspace&apos;s sessions: it is stored nowhere.</source>
        <translation>Il cammino di questo referto non è una delle sessioni dell&apos;archivio: non è salvato da nessuna parte.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="364"/>
        <source>The latest %1 of %2 visits.</source>
        <translation>Le ultime %1 di %2 visite.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="371"/>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="372"/>
        <source>Protocol</source>
        <translation>Protocollo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="375"/>
        <source>%1 SI (%)</source>
        <translation>%1 IS (%)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="403"/>
        <source>Speed and stride length over the visits</source>
        <translation>Velocità e lunghezza del ciclo nelle visite</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="409"/>
        <source>Days since the first of these visits (%1)</source>
        <translation>Giorni dalla prima di queste visite (%1)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="410"/>
        <source>m/s, m</source>
        <translation>m/s, m</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="201"/>
        <source>Other foot</source>
        <translation>Altro piede</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="153"/>
        <source>Symmetry index (Robinson et al. 1987): (left - right) / mean of the two x 100 %; 0 is symmetric, positive where the left is the larger.</source>
        <translation>Indice di simmetria (Robinson et al. 1987): (sinistra - destra) / media dei due x 100 %; 0 è simmetrico, positivo dove il sinistro è maggiore.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="202"/>
        <source>%1 — in the left / right comparison under the summary</source>
        <translation>%1 — nel confronto sinistro / destro sotto il riepilogo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="220"/>
        <source>No warnings.</source>
        <translation>Nessun avviso.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report/report_painter.cpp" line="226"/>
        <source>… and %n more warning(s): Review and the analysis JSON (passo-cli analyze --json) list them all.</source>
        <translation>
            <numerusform>… e %n altro avviso: la Revisione e il JSON dell&apos;analisi (passo-cli analyze --json) li elencano tutti.</numerusform>
            <numerusform>… e altri %n avvisi: la Revisione e il JSON dell&apos;analisi (passo-cli analyze --json) li elencano tutti.</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="231"/>
        <source>Warning: %1</source>
        <translation>Avviso: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="251"/>
        <source>%1: on page 2.</source>
        <translation>%1: a pagina 2.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="275"/>
        <source>Clinical interpretation</source>
        <translation>Interpretazione clinica</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="281"/>
        <source>Reviewed by: ____________________</source>
        <translation>Revisionato da: ____________________</translation>
    </message>
    <message>
        <location filename="../ui/report/report_painter.cpp" line="286"/>
        <source>Date: ______________</source>
        <translation>Data: ______________</translation>
    </message>
</context>
<context>
    <name>ReportWriter</name>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="89"/>
        <source>Foot-mounted inertial sensor, zero-velocity-aided navigation</source>
        <translation>Sensore inerziale sul piede, navigazione con aggiornamenti a velocità nulla</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="91"/>
        <source>Summary</source>
        <translation>Riepilogo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="116"/>
        <source>Strides, flags and warnings</source>
        <translation>Cicli, segnalazioni e avvisi</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="94"/>
        <source>Strides in the summary: those with no flag. Variability (CV) only from %1 strides. Cadence in strides (one foot) per minute.</source>
        <translation>Cicli nel riepilogo: quelli senza segnalazioni. Variabilità (CV) solo da %1 cicli. Cadenza in cicli (un piede) al minuto.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="99"/>
        <source>The strides, plots and path of this report are the %1&apos;s.</source>
        <translation>I cicli, i grafici e il percorso di questo referto sono del %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="100"/>
        <location filename="../ui/report/report_pdf.cpp" line="202"/>
        <source>left foot</source>
        <translation>piede sinistro</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="100"/>
        <location filename="../ui/report/report_pdf.cpp" line="202"/>
        <source>right foot</source>
        <translation>piede destro</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="103"/>
        <source>Step time: from the other foot&apos;s heel strike to this foot&apos;s. Double support: both feet on the ground, from this foot&apos;s heel strike to the other&apos;s toe-off and from the other&apos;s heel strike to this foot&apos;s toe-off, in % of this foot&apos;s gait cycle (Perry 1992); from both recordings on one clock.</source>
        <translation>Durata del passo: dal contatto del tallone dell&apos;altro piede a quello di questo piede. Doppio appoggio: entrambi i piedi a terra, dal contatto del tallone di questo piede al distacco dell&apos;altro e dal contatto del tallone dell&apos;altro al distacco di questo piede, in % del suo ciclo (Perry 1992); dalle due registrazioni su un unico orologio.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="109"/>
        <source>No step time or double support: on one clock the two feet do not keep one rhythm (their strides do not alternate).</source>
        <translation>Niente durata del passo né doppio appoggio: su un unico orologio i due piedi non tengono un unico ritmo (i loro cicli non si alternano).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="133"/>
        <source>%1 strides found, %2 in the summary. Flagged: %3 partial (gait initiation or termination), %4 turns, %5 saturated, %6 low quality, %7 excluded by the clinician.</source>
        <translation>%1 cicli trovati, %2 nel riepilogo. Segnalati: %3 parziali (inizio o fine del cammino), %4 in curva, %5 saturati, %6 di bassa qualità, %7 esclusi dal clinico.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="142"/>
        <source>%1 steps back (walked backwards).</source>
        <translation>%1 passi indietro (camminato all&apos;indietro).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="149"/>
        <source>Gait phases: foot pitch rate, stance shaded</source>
        <translation>Fasi del cammino: velocità di beccheggio del piede, appoggio ombreggiato</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="150"/>
        <location filename="../ui/report/report_pdf.cpp" line="204"/>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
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
        <translation>%1, media ± DS di %2 cicli</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="182"/>
        <source>Gait cycle (%), heel strike to heel strike</source>
        <translation>Ciclo del passo (%), da contatto a contatto del tallone</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="194"/>
        <source>toe-off</source>
        <translation>distacco</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="201"/>
        <source>Stride length and speed, both feet (the %1&apos;s as triangles)</source>
        <translation>Lunghezza del ciclo e velocità, entrambi i piedi (quelli del %1 come triangoli)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="203"/>
        <source>Stride length and speed over the walk (strides in the summary)</source>
        <translation>Lunghezza del ciclo e velocità lungo il cammino (cicli nel riepilogo)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="205"/>
        <source>m, m/s</source>
        <translation>m, m/s</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="232"/>
        <source>Gait phases and gait cycle</source>
        <translation>Fasi e ciclo del cammino</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="237"/>
        <source>Foot pitch</source>
        <translation>Beccheggio del piede</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="237"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="239"/>
        <source>Pitch rate</source>
        <translation>Velocità di beccheggio</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="244"/>
        <source>HS heel strike, FF foot-flat, HO heel-off, TO toe-off (Sabatini et al. 2005). Pitch: toes up positive.</source>
        <translation>HS contatto del tallone, FF piede piatto, HO sollevamento del tallone, TO distacco delle dita (Sabatini et al. 2005). Beccheggio: positivo con le punte in su.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="290"/>
        <source>Top view; grid %1 m; colour: speed, blue slow to red fast; dots: foot-flat</source>
        <translation>Vista dall&apos;alto; griglia %1 m; colore: velocità, blu lento, rosso veloce; punti: piede piatto</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="301"/>
        <source>Flags</source>
        <translation>Segnalazioni</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="322"/>
        <source>Foot path</source>
        <translation>Traiettoria del piede</translation>
    </message>
    <message>
        <location filename="../ui/report/report_pdf.cpp" line="332"/>
        <source>Stride table</source>
        <translation>Tabella dei cicli</translation>
    </message>
</context>
<context>
    <name>SegmentReportWriter</name>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="57"/>
        <source>Body-worn inertial sensor: gait events from the segment&apos;s signal, stride length from a model</source>
        <translation>Sensore inerziale indossato: eventi del passo dal segnale del segmento, lunghezza del ciclo da un modello</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="60"/>
        <source>Summary</source>
        <translation>Riepilogo</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="63"/>
        <source>Strides in the summary: those with no flag. Variability (CV) only from %1 strides. Cadence in steps (both feet) per minute.</source>
        <translation>Cicli nel riepilogo: quelli senza segnalazioni. Variabilità (CV) solo da %1 cicli. Cadenza in passi (entrambi i piedi) al minuto.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="69"/>
        <source>Each step from one initial contact to the next, the side of the foot that lands (the side the weight goes to); the steps of the strides in the summary.</source>
        <translation>Ogni passo da un contatto iniziale al successivo, il lato del piede che appoggia (il lato verso cui va il peso); i passi dei cicli nella sintesi.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="73"/>
        <source>Strides, method and warnings</source>
        <translation>Cicli, metodo e avvertenze</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="82"/>
        <source>%1 of low quality: an implausible time or length</source>
        <translation>%1 di bassa qualità: durata o lunghezza non plausibile</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="84"/>
        <source>%1 turning: the heading changed by more than %2 deg; </source>
        <translation>%1 in curva: la direzione è cambiata di più di %2°; </translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="87"/>
        <source>%1 strides found, %2 in the summary (%3). %4 initial contacts in %5 walking bouts.</source>
        <translation>%1 cicli trovati, %2 nel riepilogo (%3). %4 contatti iniziali in %5 tratti di cammino.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="93"/>
        <source>Gait events: %1.</source>
        <translation>Eventi del passo: %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="96"/>
        <source>Turns of the trunk (yaw rate; El-Gohary et al. 2014): %1.</source>
        <translation>Rotazioni del tronco (velocità di imbardata; El-Gohary et al. 2014): %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="100"/>
        <source>Stride length: not estimated (the model needs the patient&apos;s leg length or height).</source>
        <translation>Lunghezza del ciclo: non stimata (il modello richiede la lunghezza della gamba o l&apos;altezza del paziente).</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="101"/>
        <source>Stride length: %1.</source>
        <translation>Lunghezza del ciclo: %1.</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="108"/>
        <source>Gait events: %1</source>
        <translation>Eventi del passo: %1</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="109"/>
        <location filename="../ui/report/report_segment_pdf.cpp" line="144"/>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="142"/>
        <source>Stride time and length over the walk (strides in the summary)</source>
        <translation>Durata e lunghezza dei cicli durante il cammino (cicli nel riepilogo)</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="143"/>
        <source>Stride time over the walk (strides in the summary)</source>
        <translation>Durata dei cicli durante il cammino (cicli nel riepilogo)</translation>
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
        <translation>Segnalazioni</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="199"/>
        <source>Gait events and strides</source>
        <translation>Eventi del passo e cicli</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="205"/>
        <source>Stride table</source>
        <translation>Tabella dei cicli</translation>
    </message>
    <message>
        <location filename="../ui/report/report_segment_pdf.cpp" line="222"/>
        <source>No strides.</source>
        <translation>Nessun ciclo.</translation>
    </message>
</context>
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
    <name>passo::AccelFlipsPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="119"/>
        <source>Accelerometer: six faces and six edges</source>
        <translation>Accelerometro: sei facce e sei spigoli</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="120"/>
        <source>Lay the sensor on each of its six faces, then on six of its edges, %1 s still each: the poses calibrate the accelerometer, the turns between them the gyroscope&apos;s gain.</source>
        <translation>Appoggiate il sensore su ciascuna delle sue sei facce, poi su sei dei suoi spigoli, fermo %1 s ogni volta: le pose calibrano l&apos;accelerometro, le rotazioni tra una posa e l&apos;altra il guadagno del giroscopio.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>+X up</source>
        <translation>+X in alto</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>−X up</source>
        <translation>−X in alto</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>+Y up</source>
        <translation>+Y in alto</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>−Y up</source>
        <translation>−Y in alto</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>+Z up</source>
        <translation>+Z in alto</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="124"/>
        <source>−Z up</source>
        <translation>−Z in alto</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="138"/>
        <source>still %p %</source>
        <translation>fermo %p %</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="145"/>
        <source>Stillness</source>
        <translation>Immobilità</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="161"/>
        <source>Edges: %1 of %2</source>
        <translation>Spigoli: %1 di %2</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="166"/>
        <source>Moving: rest the sensor on an edge and let go.</source>
        <translation>In movimento: appoggiate il sensore su uno spigolo e lasciatelo.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="170"/>
        <source>Flat on a face: tilt it onto an edge, between two faces.</source>
        <translation>Piatto su una faccia: inclinatelo su uno spigolo, tra due facce.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="176"/>
        <source>This edge is done: rest it on another one.</source>
        <translation>Questo spigolo è fatto: appoggiatelo su un altro.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="186"/>
        <source>All six faces and six edges taken.</source>
        <translation>Tutte e sei le facce e sei spigoli acquisiti.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="205"/>
        <source>Moving: put the sensor down on a face and let go.</source>
        <translation>In movimento: appoggiate il sensore su una faccia e lasciatelo.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="209"/>
        <source>Not flat (%1° off a face): lay it flat on the table.</source>
        <translation>Non in piano (%1° da una faccia): appoggiatelo in piano sul tavolo.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="213"/>
        <source>This face is done: turn the sensor to a face not yet ticked.</source>
        <translation>Questa faccia è fatta: girate il sensore su una faccia non ancora spuntata.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="222"/>
        <source>All six faces taken: now six edges.</source>
        <translation>Tutte e sei le facce acquisite: ora sei spigoli.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="180"/>
        <location filename="../ui/calibration_wizard.cpp" line="216"/>
        <source>Hold still…</source>
        <translation>Tenete fermo…</translation>
    </message>
</context>
<context>
    <name>passo::AuditLogView</name>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>When (UTC)</source>
        <translation>Quando (UTC)</translation>
    </message>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>User</source>
        <translation>Utente</translation>
    </message>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>Action</source>
        <translation>Azione</translation>
    </message>
    <message>
        <location filename="../ui/audit_log_view.cpp" line="11"/>
        <source>Details</source>
        <translation>Dettagli</translation>
    </message>
</context>
<context>
    <name>passo::CalibrationPage</name>
    <message>
        <location filename="../ui/calibration_page.cpp" line="14"/>
        <source>&lt;h2&gt;Calibration&lt;/h2&gt;&lt;p&gt;Calibrate the sensor in the room before the walk (Sabatini: body-fixed sensors need frequent calibration): the sensor on each of its six faces and six of its edges on the table (the turns between them calibrate the gyroscope as well as the accelerometer), a gyroscope rest, a magnetometer rotation away from metal. It takes about three minutes; the wizard guides each step.&lt;/p&gt;</source>
        <translation>&lt;h2&gt;Calibrazione&lt;/h2&gt;&lt;p&gt;Calibrate il sensore nella stanza prima del cammino (Sabatini: i sensori indossati richiedono calibrazioni frequenti): il sensore su ciascuna delle sue sei facce e su sei dei suoi spigoli sul tavolo (le rotazioni fra l&apos;una e l&apos;altra calibrano il giroscopio oltre all&apos;accelerometro), una pausa del giroscopio, una rotazione del magnetometro lontano dai metalli. Richiede circa tre minuti; l&apos;assistente guida ogni passaggio.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="19"/>
        <source>Start the calibration wizard</source>
        <translation>Avvia la procedura di calibrazione</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="20"/>
        <source>Skip: the device is factory-calibrated</source>
        <translation>Salta: il dispositivo è calibrato in fabbrica</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="40"/>
        <source>Calibration saved for %1.</source>
        <translation>Calibrazione salvata per %1.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_page.cpp" line="41"/>
        <source>No calibration saved.</source>
        <translation>Nessuna calibrazione salvata.</translation>
    </message>
</context>
<context>
    <name>passo::CalibrationWizard</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="517"/>
        <source>Calibration</source>
        <translation>Calibrazione</translation>
    </message>
</context>
<context>
    <name>passo::CsvMappingDialog</name>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="37"/>
        <source>Import another CSV layout</source>
        <translation>Importa un CSV di altro formato</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="39"/>
        <source>Which of the file&apos;s columns hold each sensor&apos;s x, y and z, and in which units. The accelerometer reads specific force (+1 g up at rest).</source>
        <translation>Quali colonne del file contengono x, y e z di ciascun sensore, e in quali unità. L&apos;accelerometro misura la forza specifica (+1 g verso l&apos;alto a riposo).</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="43"/>
        <source>Accelerometer x, y, z</source>
        <translation>Accelerometro x, y, z</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="43"/>
        <source>Gyroscope x, y, z</source>
        <translation>Giroscopio x, y, z</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="43"/>
        <source>Magnetometer x, y, z</source>
        <translation>Magnetometro x, y, z</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="50"/>
        <source>none</source>
        <translation>nessuna</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="50"/>
        <source>choose</source>
        <translation>scegliere</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="61"/>
        <source>none: rows at the sample rate</source>
        <translation>nessuna: righe alla frequenza di campionamento</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="67"/>
        <source>Time</source>
        <translation>Tempo</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="71"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="73"/>
        <source>Sample rate</source>
        <translation>Frequenza di campionamento</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="76"/>
        <source>not known</source>
        <translation>non nota</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="78"/>
        <source>Sensor placement</source>
        <translation>Posizione del sensore</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="84"/>
        <source>Import</source>
        <translation>Importa</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="100"/>
        <source>Choose the accelerometer&apos;s x, y and z columns.</source>
        <translation>Scegliere le colonne x, y e z dell&apos;accelerometro.</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="101"/>
        <source>Choose the gyroscope&apos;s x, y and z columns.</source>
        <translation>Scegliere le colonne x, y e z del giroscopio.</translation>
    </message>
    <message>
        <location filename="../ui/csv_mapping_dialog.cpp" line="102"/>
        <source>Choose all three magnetometer columns, or none.</source>
        <translation>Scegliere tutte e tre le colonne del magnetometro, o nessuna.</translation>
    </message>
</context>
<context>
    <name>passo::DeviceStream</name>
    <message>
        <location filename="../ui/device_stream.cpp" line="60"/>
        <source>The simulated device could not start: %1</source>
        <translation>Il dispositivo simulato non si avvia: %1</translation>
    </message>
    <message>
        <location filename="../ui/device_stream.cpp" line="64"/>
        <source>The simulated device stopped: %1</source>
        <translation>Il dispositivo simulato si è fermato: %1</translation>
    </message>
</context>
<context>
    <name>passo::GaitCycleChart</name>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="43"/>
        <source>%1: mean ± SD of %2 cycles</source>
        <translation>%1: media ± DS di %2 cicli</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="46"/>
        <source>Gait cycle (%)</source>
        <translation>Ciclo del passo (%)</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="74"/>
        <source>± SD</source>
        <translation>± DS</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="77"/>
        <source>mean</source>
        <translation>media</translation>
    </message>
    <message>
        <location filename="../ui/gait_cycle_chart.cpp" line="80"/>
        <source>toe-off</source>
        <translation>distacco</translation>
    </message>
</context>
<context>
    <name>passo::GaitPhaseChart</name>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="52"/>
        <location filename="../ui/gait_phase_chart.cpp" line="202"/>
        <source>Gait phases: foot pitch rate, stance shaded</source>
        <translation>Fasi del cammino: velocità di beccheggio del piede, appoggio ombreggiato</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="60"/>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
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
        <translation>appoggio</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="79"/>
        <source>selected stride</source>
        <translation>ciclo selezionato</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="84"/>
        <location filename="../ui/gait_phase_chart.cpp" line="204"/>
        <source>pitch rate</source>
        <translation>velocità di beccheggio</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="155"/>
        <source>heel strike</source>
        <translation>contatto del tallone</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="156"/>
        <source>foot-flat</source>
        <translation>piede piatto</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="157"/>
        <source>heel-off</source>
        <translation>sollevamento del tallone</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="158"/>
        <source>toe-off</source>
        <translation>distacco</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="160"/>
        <source>initial contact</source>
        <translation>contatto iniziale</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="160"/>
        <source>initial contact, left</source>
        <translation>contatto iniziale, sinistro</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="161"/>
        <source>initial contact, right</source>
        <translation>contatto iniziale, destro</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="162"/>
        <source>initial contact, side unknown</source>
        <translation>contatto iniziale, lato sconosciuto</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="163"/>
        <source>final contact</source>
        <translation>contatto finale</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="246"/>
        <source>Gait events: vertical acceleration of the lower back</source>
        <translation>Eventi del passo: accelerazione verticale della zona lombare</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="247"/>
        <source>Gait events: sagittal angular rate of the shank, stance shaded</source>
        <translation>Eventi del passo: velocità angolare sagittale della gamba, appoggio ombreggiato</translation>
    </message>
    <message>
        <location filename="../ui/gait_phase_chart.cpp" line="248"/>
        <source>Gait events: sagittal angular rate of the thigh</source>
        <translation>Eventi del passo: velocità angolare sagittale della coscia</translation>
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
        <translation>Giroscopio: riposo</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="252"/>
        <source>Leave the sensor still on the table for %1 s. The countdown starts again if it moves.</source>
        <translation>Lasciate il sensore fermo sul tavolo per %1 s. Il conto alla rovescia riparte se si muove.</translation>
    </message>
</context>
<context>
    <name>passo::LiveChart</name>
    <message>
        <location filename="../ui/live_chart.cpp" line="28"/>
        <source>Device time (s)</source>
        <translation>Tempo del dispositivo (s)</translation>
    </message>
</context>
<context>
    <name>passo::MagRotationPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="287"/>
        <source>Magnetometer: rotation</source>
        <translation>Magnetometro: rotazione</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="288"/>
        <source>Away from metal, turn the sensor slowly in every direction, like painting the inside of a ball, until the coverage reaches %1 %.</source>
        <translation>Lontano dai metalli, ruotate lentamente il sensore in ogni direzione, come per dipingere l&apos;interno di una palla, finché la copertura raggiunge il %1 %.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="293"/>
        <source>sphere covered: %p %</source>
        <translation>sfera coperta: %p %</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="300"/>
        <source>Field directions seen (the whole map is the whole sphere)</source>
        <translation>Direzioni del campo viste (la mappa intera è la sfera intera)</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="308"/>
        <source>around (°)</source>
        <translation>intorno (°)</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="311"/>
        <source>up / down</source>
        <translation>su / giù</translation>
    </message>
</context>
<context>
    <name>passo::MainWindow</name>
    <message>
        <location filename="../ui/main_window.cpp" line="48"/>
        <source>Passo — gait assessment</source>
        <translation>Passo — analisi del cammino</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="103"/>
        <source>Ready</source>
        <translation>Pronto</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="132"/>
        <source>Session started for %1: calibrate, then record</source>
        <translation>Sessione avviata per %1: calibrate, poi registrate</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="143"/>
        <source>The workspace could not be opened: %1</source>
        <translation>Impossibile aprire l&apos;archivio: %1</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/main_window.cpp" line="149"/>
        <source>%n unfinished recording(s) recovered in the workspace</source>
        <translation>
            <numerusform>%n registrazione non terminata recuperata nell&apos;archivio</numerusform>
            <numerusform>%n registrazioni non terminate recuperate nell&apos;archivio</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="166"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="167"/>
        <source>&amp;Open recording…</source>
        <translation>&amp;Apri registrazione…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="169"/>
        <source>&amp;Import APDM or Xsens export…</source>
        <translation>&amp;Importa un export APDM o Xsens…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="170"/>
        <source>Import another CSV &amp;layout…</source>
        <translation>Importa un CSV di altro &amp;formato…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="172"/>
        <source>E&amp;xport patient…</source>
        <translation>E&amp;sporta paziente…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="173"/>
        <source>Im&amp;port patient…</source>
        <translation>Im&amp;porta paziente…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="175"/>
        <source>&amp;Quit</source>
        <translation>&amp;Esci</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="178"/>
        <source>&amp;Settings</source>
        <translation>&amp;Impostazioni</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="179"/>
        <source>&amp;Language…</source>
        <translation>&amp;Lingua…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="181"/>
        <source>&amp;Help</source>
        <translation>&amp;Aiuto</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="182"/>
        <source>Audit &amp;log…</source>
        <translation>Registro di &amp;controllo…</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="183"/>
        <source>&amp;About Passo</source>
        <translation>&amp;Informazioni su Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="189"/>
        <source>choose the patient on the Patient &amp; session page first</source>
        <translation>scegliere prima il paziente nella pagina Paziente e sessione</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="201"/>
        <source>%1 exported to %2</source>
        <translation>%1 esportato in %2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="207"/>
        <location filename="../ui/main_window.cpp" line="406"/>
        <source>no workspace is open</source>
        <translation>nessun archivio è aperto</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="217"/>
        <source>%1 is not a patient export (not JSON)</source>
        <translation>%1 non è un export di paziente (non è JSON)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="226"/>
        <source>%1 imported with their sessions</source>
        <translation>%1 importato con le sue sessioni</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="235"/>
        <location filename="../ui/main_window.cpp" line="238"/>
        <source>Export patient</source>
        <translation>Esporta paziente</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="235"/>
        <location filename="../ui/main_window.cpp" line="243"/>
        <source>Passo patient exports (*.json)</source>
        <translation>Export di pazienti Passo (*.json)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="243"/>
        <location filename="../ui/main_window.cpp" line="246"/>
        <source>Import patient</source>
        <translation>Importa paziente</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="252"/>
        <location filename="../ui/main_window.cpp" line="253"/>
        <source>Could not open the recording</source>
        <translation>Impossibile aprire la registrazione</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="258"/>
        <source>Opened %1</source>
        <translation>Aperto %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="267"/>
        <source>Opened %1 with the %2 sensor&apos;s %3</source>
        <translation>Aperto %1 con %3 del sensore %2</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="270"/>
        <source>The thigh recording was not added: %1</source>
        <translation>La registrazione della coscia non è stata aggiunta: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="272"/>
        <source>The other foot&apos;s recording was not compared: %1</source>
        <translation>La registrazione dell&apos;altro piede non è stata confrontata: %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="284"/>
        <source>Opened %1; the %2 sensor&apos;s recording is %3 (File &gt; Open recording)</source>
        <translation>Aperto %1; la registrazione del sensore %2 è %3 (File &gt; Apri registrazione)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="289"/>
        <source>Open recording</source>
        <translation>Apri registrazione</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="290"/>
        <source>Passo recordings (*.csv)</source>
        <translation>Registrazioni Passo (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="305"/>
        <source>The export holds %1 sensors: choose one.</source>
        <translation>L&apos;export contiene %1 sensori: sceglierne uno.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="306"/>
        <source>The export holds no sensor &apos;%1&apos;.</source>
        <translation>L&apos;export non contiene il sensore &apos;%1&apos;.</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="315"/>
        <source>Import an export</source>
        <translation>Importa un export</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="316"/>
        <source>APDM or Xsens exports (*.csv *.txt)</source>
        <translation>Export APDM o Xsens (*.csv *.txt)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="323"/>
        <source>Sample rate</source>
        <translation>Frequenza di campionamento</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="324"/>
        <source>The export does not say its sample rate. Sample rate (Hz):</source>
        <translation>L&apos;export non indica la frequenza di campionamento. Frequenza (Hz):</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>Sensor</source>
        <translation>Sensore</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="334"/>
        <source>The export holds several sensors. Sensor:</source>
        <translation>L&apos;export contiene più sensori. Sensore:</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="345"/>
        <location filename="../ui/main_window.cpp" line="346"/>
        <source>Could not import the export</source>
        <translation>Impossibile importare l&apos;export</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="373"/>
        <source>Import another CSV layout</source>
        <translation>Importa un CSV di altro formato</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="374"/>
        <source>CSV files (*.csv *.txt)</source>
        <translation>File CSV (*.csv *.txt)</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="389"/>
        <location filename="../ui/main_window.cpp" line="390"/>
        <source>Could not import the file</source>
        <translation>Impossibile importare il file</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="399"/>
        <source>Language</source>
        <translation>Lingua</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="399"/>
        <source>Language (applies at the next start):</source>
        <translation>Lingua (attiva dal prossimo avvio):</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="406"/>
        <location filename="../ui/main_window.cpp" line="415"/>
        <source>Audit log</source>
        <translation>Registro di controllo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="410"/>
        <source>Audit log of %1</source>
        <translation>Registro di controllo di %1</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="429"/>
        <source>About Passo</source>
        <translation>Informazioni su Passo</translation>
    </message>
    <message>
        <location filename="../ui/main_window.cpp" line="430"/>
        <source>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Clinical gait assessment with body-worn inertial sensors.&lt;/p&gt;&lt;p&gt;Algorithm version %2&lt;/p&gt;&lt;p&gt;Open source. The demo walk is x-io Technologies&apos; Gait-Tracking recording (MIT licence).&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Passo %1&lt;/h3&gt;&lt;p&gt;Analisi clinica del cammino con sensori inerziali indossabili.&lt;/p&gt;&lt;p&gt;Versione degli algoritmi %2&lt;/p&gt;&lt;p&gt;Open source. Il cammino dimostrativo è la registrazione Gait-Tracking di x-io Technologies (licenza MIT).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>passo::PathView</name>
    <message>
        <location filename="../ui/path_view.cpp" line="173"/>
        <source>speed (m/s)</source>
        <translation>velocità (m/s)</translation>
    </message>
</context>
<context>
    <name>passo::PatientPage</name>
    <message>
        <location filename="../ui/patient_page.cpp" line="44"/>
        <source>Search by id or name</source>
        <translation>Cerca per codice o nome</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="51"/>
        <source>New patient</source>
        <translation>Nuovo paziente</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="59"/>
        <source>e.g. P-0042 (no names needed)</source>
        <translation>es. P-0042 (non servono nomi)</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="63"/>
        <source>not given</source>
        <translation>non indicato</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="67"/>
        <source>not recorded</source>
        <translation>non registrato</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="68"/>
        <source>female</source>
        <translation>femmina</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="69"/>
        <source>male</source>
        <translation>maschio</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="70"/>
        <source>other</source>
        <translation>altro</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="77"/>
        <source>Patient id</source>
        <translation>Codice paziente</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="78"/>
        <source>Name (optional)</source>
        <translation>Nome (facoltativo)</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="79"/>
        <source>Birth year</source>
        <translation>Anno di nascita</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="80"/>
        <source>Sex</source>
        <translation>Sesso</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="81"/>
        <source>Height</source>
        <translation>Altezza</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="82"/>
        <source>Leg length</source>
        <translation>Lunghezza della gamba</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="83"/>
        <source>Foot length</source>
        <translation>Lunghezza del piede</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="84"/>
        <source>Notes</source>
        <translation>Note</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="85"/>
        <source>Save patient</source>
        <translation>Salva paziente</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="88"/>
        <source>Patient saved</source>
        <translation>Paziente salvato</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="90"/>
        <source>Patient</source>
        <translation>Paziente</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="102"/>
        <source>none</source>
        <translation>nessuno</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="107"/>
        <source>A second sensor recorded at the same time: the other foot, or the thigh of the shank&apos;s leg (double-segment stride length)</source>
        <translation>Un secondo sensore registrato contemporaneamente: l&apos;altro piede, o la coscia dello stesso arto della gamba (lunghezza del ciclo a due segmenti)</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="111"/>
        <source>Start the session</source>
        <translation>Avvia la sessione</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="124"/>
        <source>Test protocol</source>
        <translation>Protocollo del test</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="125"/>
        <source>Sensor placement</source>
        <translation>Posizione del sensore</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="126"/>
        <source>Second sensor</source>
        <translation>Secondo sensore</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="127"/>
        <source>New session</source>
        <translation>Nuova sessione</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="147"/>
        <source>Mark 14 m on the floor; the patient walks at their usual speed; the middle 10 m count.</source>
        <translation>Segnate 14 m sul pavimento; il paziente cammina alla sua velocità abituale; contano i 10 m centrali.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="149"/>
        <source>Two minutes of walking as far as possible, turning at the cones.</source>
        <translation>Due minuti di cammino percorrendo la massima distanza, girando ai coni.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="151"/>
        <source>Six minutes back and forth along a 30 m corridor; rests are allowed, the clock runs on.</source>
        <translation>Sei minuti avanti e indietro in un corridoio di 30 m; le pause sono ammesse, il tempo continua.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="153"/>
        <source>From a chair: stand up, walk 3 m, turn, walk back, sit down.</source>
        <translation>Da una sedia: alzarsi, camminare 3 m, girarsi, tornare, sedersi.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="155"/>
        <source>Set the belt speed and incline; record once the walking is steady.</source>
        <translation>Impostate velocità e pendenza del nastro; registrate quando il cammino è stabile.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="157"/>
        <source>Walk at the usual speed along a straight path, with turns if needed.</source>
        <translation>Camminare alla velocità abituale su un percorso rettilineo, con curve se necessario.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="160"/>
        <source>Strap the sensor on the instep, x forward if the strap allows (any orientation works).</source>
        <translation>Fissate il sensore sul collo del piede, x in avanti se la fascia lo consente (va bene qualsiasi orientamento).</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="225"/>
        <source>No workspace is open.</source>
        <translation>Nessun archivio aperto.</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="230"/>
        <source>Give the patient an id (a pseudonym such as P-0042).</source>
        <translation>Date al paziente un codice (uno pseudonimo come P-0042).</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="241"/>
        <source>The patient could not be saved: %1</source>
        <translation>Impossibile salvare il paziente: %1</translation>
    </message>
    <message>
        <location filename="../ui/patient_page.cpp" line="254"/>
        <source>The second sensor is on %1 too: choose another segment for it</source>
        <translation>Anche il secondo sensore è su %1: sceglietegli un altro segmento</translation>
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
        <translation>fino all&apos;arresto</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="64"/>
        <source>Refresh</source>
        <translation>Aggiorna</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="72"/>
        <source>Where the sensor is strapped: the session&apos;s placement (Patient and session)</source>
        <translation>Dove è fissato il sensore: la posizione della sessione (Paziente e sessione)</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="73"/>
        <source>Sensor placement</source>
        <translation>Posizione del sensore</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="74"/>
        <source>Device</source>
        <translation>Dispositivo</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="75"/>
        <source>Second sensor&apos;s device</source>
        <translation>Dispositivo del secondo sensore</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="76"/>
        <source>Protocol</source>
        <translation>Protocollo</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="77"/>
        <source>Duration</source>
        <translation>Durata</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="81"/>
        <source>Start recording</source>
        <translation>Avvia la registrazione</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="82"/>
        <source>Stop</source>
        <translation>Ferma</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="92"/>
        <source>Mark way-point</source>
        <translation>Segna punto di passaggio</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="93"/>
        <source>Note this moment in the recording (a cone passed, a turn) (W)</source>
        <translation>Annota questo momento nella registrazione (un cono superato, una curva) (W)</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="104"/>
        <source> steps/min</source>
        <translation> passi/min</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="105"/>
        <source>off</source>
        <translation>spento</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="122"/>
        <source>Metronome</source>
        <translation>Metronomo</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="127"/>
        <source>Not recording.</source>
        <translation>Registrazione non in corso.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="134"/>
        <source>Angular rate, last 10 s</source>
        <translation>Velocità angolare, ultimi 10 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="134"/>
        <source>deg/s</source>
        <translation>°/s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="135"/>
        <source>Specific force, last 10 s</source>
        <translation>Forza specifica, ultimi 10 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="135"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="136"/>
        <source>Magnetic field, last 10 s</source>
        <translation>Campo magnetico, ultimi 10 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="136"/>
        <source>field</source>
        <translation>campo</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="179"/>
        <source>Recording problem (%1): %2</source>
        <translation>Problema di registrazione (%1): %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="196"/>
        <source>Simulated device (a walking patient)</source>
        <translation>Dispositivo simulato (un paziente che cammina)</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="168"/>
        <source>Recording problem: %1</source>
        <translation>Problema di registrazione: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="223"/>
        <source>&lt;b&gt;%1&lt;/b&gt; and &lt;b&gt;%2&lt;/b&gt;</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; e &lt;b&gt;%2&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="232"/>
        <source>Both sensors are on %1: choose the second sensor&apos;s own device</source>
        <translation>Entrambi i sensori sono su %1: scegliete il dispositivo del secondo sensore</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="238"/>
        <source>The simulated device walks a foot, a shank or a thigh, not a %1: choose a sensor</source>
        <translation>Il dispositivo simulato cammina con un piede, una gamba o una coscia, non con %1: scegliete un sensore</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="299"/>
        <source>Recording to %1</source>
        <translation>Registrazione in %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="334"/>
        <location filename="../ui/recording_page.cpp" line="390"/>
        <source>Strides: %1</source>
        <translation>Cicli: %1</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="335"/>
        <source>%1 s of %2 s</source>
        <translation>%1 s di %2 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="336"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="347"/>
        <source>%1 samples, %2 Hz; %3 lost, %4 corrupted</source>
        <translation>%1 campioni, %2 Hz; %3 persi, %4 corrotti</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="353"/>
        <source>&lt;b&gt;The device is disconnected&lt;/b&gt;: reconnecting… </source>
        <translation>&lt;b&gt;Il dispositivo è scollegato&lt;/b&gt;: riconnessione… </translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="355"/>
        <source>&lt;b style=&apos;color:#a33a00&apos;&gt;Data is being lost on the link&lt;/b&gt; (move closer, check the cable): </source>
        <translation>&lt;b style=&apos;color:#a33a00&apos;&gt;Si stanno perdendo dati sul collegamento&lt;/b&gt; (avvicinatevi, controllate il cavo): </translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="396"/>
        <location filename="../ui/recording_page.cpp" line="398"/>
        <source>Recorded %1 samples to %2</source>
        <translation>Registrati %1 campioni in %2</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="414"/>
        <source>10 m walk: the patient walks 14 m at their usual speed; the middle 10 m are timed. Stop after the line.</source>
        <translation>Cammino di 10 m: il paziente percorre 14 m alla velocità abituale; si cronometrano i 10 m centrali. Fermatevi dopo la linea.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="416"/>
        <source>2-minute walk: walk as far as possible for two minutes, turning at the cones.</source>
        <translation>Cammino di 2 minuti: percorrere la massima distanza in due minuti, girando ai coni.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="418"/>
        <source>6-minute walk: walk as far as possible for six minutes back and forth along the corridor; rests are allowed.</source>
        <translation>Cammino di 6 minuti: percorrere la massima distanza in sei minuti avanti e indietro nel corridoio; le pause sono ammesse.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="421"/>
        <source>Timed Up and Go: stand up from the chair, walk 3 m, turn, walk back and sit down. Mark a way-point (W) at &quot;go&quot; and when seated again: the test is timed between them, and a foot or lower-back sensor splits it into rise, walk out, turn, walk back, turn and sit.</source>
        <translation>Timed Up and Go: alzarsi dalla sedia, camminare 3 m, girarsi, tornare e sedersi. Segnate un punto di passaggio (W) al &quot;via&quot; e quando è di nuovo seduto: il test è cronometrato tra i due, e un sensore al piede o nella zona lombare lo divide in alzata, andata, giro, ritorno, giro e seduta.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="425"/>
        <source>Free walk: walk at the usual speed; stop when enough strides are recorded.</source>
        <translation>Cammino libero: camminare alla velocità abituale; fermatevi quando sono registrati abbastanza cicli.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="427"/>
        <source>Treadmill: set the belt speed and incline, wait for steady walking, then record.</source>
        <translation>Tapis roulant: impostate velocità e pendenza, attendete un cammino stabile, poi registrate.</translation>
    </message>
    <message>
        <location filename="../ui/recording_page.cpp" line="441"/>
        <source>Way-point %1 marked</source>
        <translation>Punto di passaggio %1 segnato</translation>
    </message>
</context>
<context>
    <name>passo::ReportPage</name>
    <message>
        <location filename="../ui/report_page.cpp" line="38"/>
        <source>e.g. Dr A. Rossi</source>
        <translation>es. dott.ssa A. Rossi</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="41"/>
        <source>Printed in the report&apos;s interpretation box. Left empty, the box is there to be written by hand.</source>
        <translation>Stampata nel riquadro dell&apos;interpretazione del referto. Se vuota, il riquadro resta da compilare a mano.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="46"/>
        <source>Clinician</source>
        <translation>Clinico</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="47"/>
        <source>Clinical interpretation</source>
        <translation>Interpretazione clinica</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="50"/>
        <source>Save the report (PDF)…</source>
        <translation>Salva il referto (PDF)…</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="51"/>
        <source>Export the strides (CSV)…</source>
        <translation>Esporta i cicli (CSV)…</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="78"/>
        <source>Page width</source>
        <translation>Larghezza della pagina</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="79"/>
        <source>Whole page</source>
        <translation>Pagina intera</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="115"/>
        <source>No walk to report yet: record one, or open a recording, and review it.</source>
        <translation>Nessun cammino da refertare: registratene uno, o aprite una registrazione, e rivedetelo.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="116"/>
        <source>The report&apos;s pages show here once a walk is reviewed.</source>
        <translation>Le pagine del referto compaiono qui quando un cammino è stato rivisto.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="121"/>
        <source>no patient</source>
        <translation>nessun paziente</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="121"/>
        <source>patient %1</source>
        <translation>paziente %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="124"/>
        <source>The report of %1 (%2), as reviewed: the corrections made in Review are in it.</source>
        <translation>Il referto di %1 (%2), come rivisto: contiene le correzioni fatte in Revisione.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="156"/>
        <source>The session&apos;s interpretation could not be read: %1</source>
        <translation>Non è stato possibile leggere l&apos;interpretazione della sessione: %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="162"/>
        <source>Kept with the session, written %1.</source>
        <translation>Conservata con la sessione, scritta il %1.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="166"/>
        <source>This walk is no session of the workspace: its interpretation is in its PDF only.</source>
        <translation>Questo cammino non è una sessione dell&apos;archivio: la sua interpretazione è solo nel suo PDF.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="178"/>
        <source>The interpretation was not kept in the workspace: %1</source>
        <translation>L&apos;interpretazione non è stata conservata nell&apos;archivio: %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="182"/>
        <source>Kept with the session.</source>
        <translation>Conservata con la sessione.</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="200"/>
        <source>No preview: no temporary folder (%1).</source>
        <translation>Nessuna anteprima: nessuna cartella temporanea (%1).</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="222"/>
        <source>Writing the report&apos;s pages...</source>
        <translation>Scrittura delle pagine del referto...</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="228"/>
        <source>No preview: the report could not be written: %1</source>
        <translation>Nessuna anteprima: non è stato possibile scrivere il referto: %1</translation>
    </message>
    <message>
        <location filename="../ui/report_page.cpp" line="233"/>
        <source>No preview: the report&apos;s PDF could not be read back.</source>
        <translation>Nessuna anteprima: non è stato possibile rileggere il PDF del referto.</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/report_page.cpp" line="237"/>
        <source>The report as it will be saved: %n page(s).</source>
        <translation>
            <numerusform>Il referto come sarà salvato: %n pagina.</numerusform>
            <numerusform>Il referto come sarà salvato: %n pagine.</numerusform>
        </translation>
    </message>
</context>
<context>
    <name>passo::ResultPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="375"/>
        <source>Result</source>
        <translation>Risultato</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="381"/>
        <source>The calibration from the recorded steps. Save it to use it for this sensor&apos;s recordings.</source>
        <translation>La calibrazione dai passaggi registrati. Salvatela per usarla con le registrazioni di questo sensore.</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="377"/>
        <source>Save to the workspace</source>
        <translation>Salva nell&apos;archivio</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="405"/>
        <source>&lt;h3&gt;Accelerometer&lt;/h3&gt;&lt;p&gt;%1 poses; residual |f| − g: %2 m/s² RMS.&lt;br&gt;Scale factors %3 counts per m/s²; axes off their nominal directions %4°.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Accelerometro&lt;/h3&gt;&lt;p&gt;%1 pose; residuo |f| − g: %2 m/s² RMS.&lt;br&gt;Fattori di scala %3 conteggi per m/s²; assi fuori dalle direzioni nominali %4°.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="413"/>
        <source>&lt;h3&gt;Accelerometer&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Accelerometro&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="420"/>
        <source>&lt;h3&gt;Gyroscope&lt;/h3&gt;&lt;p&gt;Bias %1 °/s from %2 s of rest.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Giroscopio&lt;/h3&gt;&lt;p&gt;Offset %1 °/s da %2 s di riposo.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="429"/>
        <source>&lt;p&gt;Gain and axes from the turns between the accelerometer&apos;s poses (Tedaldi et al. 2014): scale factors %1 counts per rad/s; axes off their nominal directions %2°.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Guadagno e assi dalle rotazioni tra le pose dell&apos;accelerometro (Tedaldi et al. 2014): fattori di scala %1 conteggi per rad/s; assi fuori dalla direzione nominale di %2°.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="434"/>
        <source>&lt;p&gt;Gain: nominal, not fitted from the accelerometer&apos;s poses: %1.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Guadagno: nominale, non stimato dalle pose dell&apos;accelerometro: %1.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="439"/>
        <source>&lt;h3&gt;Gyroscope&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Giroscopio&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="449"/>
        <source>&lt;h3&gt;Magnetometer&lt;/h3&gt;&lt;p&gt;Hard iron %1; %2 % of the sphere covered, %3 samples used, %4 rejected.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Magnetometro&lt;/h3&gt;&lt;p&gt;Hard iron %1; %2 % della sfera coperta, %3 campioni usati, %4 scartati.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="456"/>
        <source>&lt;h3&gt;Magnetometer&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</source>
        <translation>&lt;h3&gt;Magnetometro&lt;/h3&gt;&lt;p style=&apos;color:#a33a00&apos;&gt;%1&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="461"/>
        <source>&lt;p&gt;Every step was skipped: the device&apos;s own calibration is used.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Ogni passaggio è stato saltato: si usa la calibrazione del dispositivo.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="474"/>
        <source>Warning: %1</source>
        <translation>Avviso: %1</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="481"/>
        <source>&lt;p&gt;This is the first calibration of this sensor.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Questa è la prima calibrazione di questo sensore.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="484"/>
        <source>&lt;h3&gt;Against the previous calibration&lt;/h3&gt;</source>
        <translation>&lt;h3&gt;Rispetto alla calibrazione precedente&lt;/h3&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="487"/>
        <source>&lt;p&gt;Accelerometer: scale changed %1 %, an axis turned up to %2°.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Accelerometro: scala cambiata del %1 %, un asse ruotato fino a %2°.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="493"/>
        <source>&lt;p&gt;Gyroscope: bias changed %1 rad/s.&lt;/p&gt;</source>
        <translation>&lt;p&gt;Giroscopio: offset cambiato di %1 rad/s.&lt;/p&gt;</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="504"/>
        <source>Saved</source>
        <translation>Salvato</translation>
    </message>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="504"/>
        <source>Not saved: %1</source>
        <translation>Non salvato: %1</translation>
    </message>
</context>
<context>
    <name>passo::ReviewPage</name>
    <message>
        <location filename="../ui/review_page.cpp" line="79"/>
        <source>No recording open. Use File &gt; Open recording, or start Passo with --demo.</source>
        <translation>Nessuna registrazione aperta. Usate File &gt; Apri registrazione, o avviate Passo con --demo.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="255"/>
        <source>Top view</source>
        <translation>Vista dall&apos;alto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="256"/>
        <source>Side view</source>
        <translation>Vista laterale</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="106"/>
        <source>Gait phases and cycle</source>
        <translation>Fasi e ciclo</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="107"/>
        <source>Over the walk</source>
        <translation>Lungo il cammino</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="108"/>
        <source>Signals</source>
        <translation>Segnali</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="110"/>
        <source>Visits</source>
        <translation>Visite</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="131"/>
        <location filename="../ui/review_page.cpp" line="1102"/>
        <source>Correction refused: %1</source>
        <translation>Correzione rifiutata: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="176"/>
        <source>Undo</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="176"/>
        <source>Undo the last correction</source>
        <translation>Annulla l&apos;ultima correzione</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="178"/>
        <source>Redo</source>
        <translation>Ripeti</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="178"/>
        <source>Redo the correction</source>
        <translation>Ripeti la correzione</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="185"/>
        <source>Exclude / include</source>
        <translation>Escludi / includi</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="185"/>
        <source>Leave the selected stride out of the summary, or take it back</source>
        <translation>Escludi il ciclo selezionato dal riepilogo, o reinseriscilo</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="188"/>
        <source>HS ◀</source>
        <translation>HS ◀</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="188"/>
        <source>Heel strike of the selected stride 10 ms earlier</source>
        <translation>Contatto del tallone del ciclo selezionato 10 ms prima</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="191"/>
        <source>HS ▶</source>
        <translation>HS ▶</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="191"/>
        <source>Heel strike of the selected stride 10 ms later</source>
        <translation>Contatto del tallone del ciclo selezionato 10 ms dopo</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="194"/>
        <source>TO ◀</source>
        <translation>TO ◀</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="194"/>
        <source>Toe-off of the selected stride 10 ms earlier</source>
        <translation>Distacco delle dita del ciclo selezionato 10 ms prima</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="197"/>
        <source>TO ▶</source>
        <translation>TO ▶</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="197"/>
        <source>Toe-off of the selected stride 10 ms later</source>
        <translation>Distacco delle dita del ciclo selezionato 10 ms dopo</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="200"/>
        <source>Personal K…</source>
        <translation>K personale…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="201"/>
        <source>This recording is a walk of known distance (a 10 m walk test): fit the patient&apos;s stride-length constant for this sensor and store it with the patient</source>
        <translation>Questa registrazione è una camminata di distanza nota (un test dei 10 m): stima la costante della lunghezza del ciclo del paziente per questo sensore e salvala con il paziente</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="205"/>
        <source>Speed calibration…</source>
        <translation>Calibrazione della velocità…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="206"/>
        <source>This recording and two or more of the same sensor at other paces, each a walk of known distance: fit the patient&apos;s stride length against walking speed (L = a V + b) and store it with the patient</source>
        <translation>Questa registrazione e altre due o più dello stesso sensore a velocità diverse, ciascuna un cammino di distanza nota: stima la lunghezza del ciclo del paziente in funzione della velocità del cammino (L = a V + b) e la salva con il paziente</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="211"/>
        <source>Thigh sensor…</source>
        <translation>Sensore sulla coscia…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="212"/>
        <source>Add the same leg&apos;s thigh recording (one time base): stride length from the thigh and shank double-segment model (Aminian et al. 2002)</source>
        <translation>Aggiungi la registrazione della coscia dello stesso arto (stessa base dei tempi): lunghezza del ciclo dal modello a due segmenti coscia e gamba (Aminian et al. 2002)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="216"/>
        <source>Other foot…</source>
        <translation>Altro piede…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="217"/>
        <source>Add the other foot&apos;s recording of the same walk: left-right symmetry in the summary and the report</source>
        <translation>Aggiungi la registrazione dell&apos;altro piede dello stesso cammino: simmetria sinistra-destra nel riepilogo e nel referto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="220"/>
        <source>Show the other foot</source>
        <translation>Mostra l&apos;altro piede</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="221"/>
        <source>Show the other foot&apos;s strides, plots and path; this foot&apos;s stay compared</source>
        <translation>Mostra i cicli, i grafici e il percorso dell&apos;altro piede; quelli di questo piede restano nel confronto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="229"/>
        <source>Report (PDF)…</source>
        <translation>Referto (PDF)…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="229"/>
        <source>Export the gait report as PDF</source>
        <translation>Esporta il referto del cammino in PDF</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="232"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="232"/>
        <source>Export the stride table and the summary as CSV</source>
        <translation>Esporta la tabella dei cicli e il riepilogo in CSV</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="233"/>
        <source>BIDS…</source>
        <translation>BIDS…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="233"/>
        <source>Export the raw recording as a BIDS motion dataset</source>
        <translation>Esporta la registrazione grezza come dataset BIDS motion</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="257"/>
        <source>Follow</source>
        <translation>Segui</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="258"/>
        <source>PNG…</source>
        <translation>PNG…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="259"/>
        <source>Save the 3D view as a PNG image</source>
        <translation>Salva la vista 3D come immagine PNG</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="261"/>
        <source>Save the 3D view</source>
        <translation>Salva la vista 3D</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="261"/>
        <source>PNG image (*.png)</source>
        <translation>Immagine PNG (*.png)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="262"/>
        <source>Could not save %1</source>
        <translation>Impossibile salvare %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="318"/>
        <source>The analysis was not stored in the workspace: %1</source>
        <translation>L&apos;analisi non è stata salvata nell&apos;archivio: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="336"/>
        <source>the model&apos;s general constant</source>
        <translation>la costante generale del modello</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="345"/>
        <source>the patient&apos;s speed regression (fitted %1)</source>
        <translation>la regressione sulla velocità del paziente (stimata il %1)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="346"/>
        <source>the patient&apos;s constant K = %1 (fitted %2)</source>
        <translation>la costante del paziente K = %1 (stimata il %2)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="351"/>
        <source> — fitted by algorithm %1, this is %2: fit it again</source>
        <translation> — stimata con l&apos;algoritmo %1, questo è il %2: stimatela di nuovo</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="353"/>
        <source> — fitted by an earlier algorithm (not recorded), this is %1: fit it again</source>
        <translation> — stimata con un algoritmo precedente (non registrato), questo è il %1: stimatela di nuovo</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="375"/>
        <source>%1 &lt;b&gt;%2&lt;/b&gt; steps/min</source>
        <translation>%1 &lt;b&gt;%2&lt;/b&gt; passi/min</translation>
    </message>
    <message numerus="yes">
        <location filename="../ui/review_page.cpp" line="385"/>
        <source>&lt;b&gt;%1&lt;/b&gt;: %2 strides (%3 in the summary) in %n walking bout(s)</source>
        <translation>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %2 cicli (%3 nel riepilogo) in %n tratto di cammino</numerusform>
            <numerusform>&lt;b&gt;%1&lt;/b&gt;: %2 cicli (%3 nel riepilogo) in %n tratti di cammino</numerusform>
        </translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="391"/>
        <source>Stride length: %1, with %2.</source>
        <translation>Lunghezza del ciclo: %1, con %2.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="394"/>
        <source>Turns (El-Gohary et al. 2014): %1.</source>
        <translation>Rotazioni (El-Gohary et al. 2014): %1.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="398"/>
        <source>Warning: %1</source>
        <translation>Avviso: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="400"/>
        <source>Events from %1. The gait-cycle plots and 3D path are for foot sensors; the raw signals are in the Signals tab.</source>
        <translation>Eventi da %1. I grafici del ciclo del passo e il percorso 3D sono per i sensori sul piede; i segnali grezzi sono nella scheda Segnali.</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="408"/>
        <source>initial contact</source>
        <translation>contatto iniziale</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="408"/>
        <source>final contact</source>
        <translation>contatto finale</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="454"/>
        <source>Show the left foot</source>
        <translation>Mostra il piede sinistro</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="455"/>
        <source>Show the right foot</source>
        <translation>Mostra il piede destro</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="512"/>
        <source>open a shank, thigh or lower-back recording first (a foot sensor measures its strides)</source>
        <translation>apri prima una registrazione di gamba, coscia o zona lombare (un sensore sul piede misura direttamente i suoi cicli)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="532"/>
        <source>choose the patient first: the constant is stored with them</source>
        <translation>scegli prima il paziente: la costante viene salvata con lui</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="556"/>
        <source>K = %1 from %2 %3 over %4 m, stored with the patient</source>
        <translation>K = %1 da %2 %3 su %4 m, salvata con il paziente</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="559"/>
        <source>steps</source>
        <translation>passi</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="559"/>
        <source>strides</source>
        <translation>cicli</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="569"/>
        <source>choose the patient first: the regression is stored with them</source>
        <translation>scegliere prima il paziente: la regressione viene salvata con lui</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="584"/>
        <source>%1 is a %2 recording, this one %3</source>
        <translation>%1 è una registrazione %2, questa %3</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="592"/>
        <source>three or more walks at different paces (this one and two others)</source>
        <translation>tre o più cammini a velocità diverse (questo e altri due)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="596"/>
        <source>a distance for each walk</source>
        <translation>una distanza per ogni cammino</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="603"/>
        <source>this recording</source>
        <translation>questa registrazione</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="627"/>
        <source>L = %1 V + %2 m (r² %3) from %4 walks, stored with the patient</source>
        <translation>L = %1 V + %2 m (r² %3) da %4 cammini, salvata con il paziente</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="638"/>
        <source>The same sensor&apos;s walks at other paces</source>
        <translation>I cammini dello stesso sensore ad altre velocità</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="642"/>
        <location filename="../ui/review_page.cpp" line="665"/>
        <source>Speed calibration</source>
        <translation>Calibrazione della velocità</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="644"/>
        <source>Distance of each walk between its first and its last initial contact (m):</source>
        <translation>Distanza di ogni cammino tra il primo e l&apos;ultimo contatto iniziale (m):</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="646"/>
        <source>This recording</source>
        <translation>Questa registrazione</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="665"/>
        <source>No regression was stored: %1</source>
        <translation>Nessuna regressione salvata: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="671"/>
        <source>open the shank recording first: the thigh goes with the same leg&apos;s shank</source>
        <translation>apri prima la registrazione della gamba: la coscia va con la gamba dello stesso arto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="692"/>
        <source>Thigh recording %1 added: double-segment stride length</source>
        <translation>Registrazione della coscia %1 aggiunta: lunghezza del ciclo a due segmenti</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="698"/>
        <source>The same leg&apos;s thigh recording</source>
        <translation>La registrazione della coscia dello stesso arto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="639"/>
        <location filename="../ui/review_page.cpp" line="698"/>
        <location filename="../ui/review_page.cpp" line="1044"/>
        <source>Recording (*.csv)</source>
        <translation>Registrazione (*.csv)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="702"/>
        <source>Thigh sensor</source>
        <translation>Sensore sulla coscia</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="702"/>
        <source>The thigh recording was not used: %1</source>
        <translation>La registrazione della coscia non è stata usata: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="709"/>
        <location filename="../ui/review_page.cpp" line="714"/>
        <source>Personal K</source>
        <translation>K personale</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="709"/>
        <source>Distance walked between the first and the last heel strike of this recording (m):</source>
        <translation>Distanza percorsa tra il primo e l&apos;ultimo appoggio del tallone di questa registrazione (m):</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="714"/>
        <source>No constant was stored: %1</source>
        <translation>Nessuna costante salvata: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="747"/>
        <source>Analysing %1 min of walking…</source>
        <translation>Analisi di %1 min di cammino…</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="747"/>
        <source>Cancel</source>
        <translation>Annulla</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="799"/>
        <source>Angular rate</source>
        <translation>Velocità angolare</translation>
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
        <translation>Forza specifica</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="800"/>
        <source>m/s²</source>
        <translation>m/s²</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="805"/>
        <source>&lt;b&gt;%1&lt;/b&gt; — %2 samples at %3 Hz, %4 s; %5 repeated timestamps, %6 gaps, %7 short holes</source>
        <translation>&lt;b&gt;%1&lt;/b&gt; — %2 campioni a %3 Hz, %4 s; %5 tempi ripetuti, %6 interruzioni, %7 brevi perdite di campioni</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="772"/>
        <source>nominal gains of the recording</source>
        <translation>guadagni nominali della registrazione</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="474"/>
        <source>No gait analysis: %1</source>
        <translation>Nessuna analisi del cammino: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="813"/>
        <source>calibration: %1</source>
        <translation>calibrazione: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="891"/>
        <source>heel strike</source>
        <translation>contatto del tallone</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="891"/>
        <source>toe-off</source>
        <translation>distacco</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="892"/>
        <source>Foot pitch</source>
        <translation>Beccheggio del piede</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="892"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="893"/>
        <source>Pitch rate</source>
        <translation>Velocità di beccheggio</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="925"/>
        <source> (CV %1 %)</source>
        <translation> (CV %1 %)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="935"/>
        <source>paced at &lt;b&gt;%1&lt;/b&gt; steps/min (%2 strides/min), walked at %3</source>
        <translation>ritmo imposto &lt;b&gt;%1&lt;/b&gt; passi/min (%2 cicli/min), camminato a %3</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="946"/>
        <source>; %1 events moved, %2 strides excluded by you</source>
        <translation>; %1 eventi spostati, %2 cicli esclusi da te</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="956"/>
        <source>%1 strides (%2 in the summary)%3</source>
        <translation>%1 cicli (%2 nel riepilogo)%3</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="981"/>
        <source>open one foot&apos;s recording first: the other foot&apos;s is compared with it</source>
        <translation>aprite prima la registrazione di un piede: quella dell&apos;altro piede è confrontata con essa</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="913"/>
        <source>right foot (triangles)</source>
        <translation>piede destro (triangoli)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="239"/>
        <source>3D path (colour: speed; grid %1 m)</source>
        <translation>Traiettoria 3D (colore: velocità; griglia %1 m)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="913"/>
        <source>left foot (triangles)</source>
        <translation>piede sinistro (triangoli)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="951"/>
        <source>&lt;b&gt;Left foot&lt;/b&gt;</source>
        <translation>&lt;b&gt;Piede sinistro&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="951"/>
        <source>&lt;b&gt;Right foot&lt;/b&gt;</source>
        <translation>&lt;b&gt;Piede destro&lt;/b&gt;</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="964"/>
        <source>The other foot&apos;s recording %1 added: left-right symmetry, step time and double support</source>
        <translation>Registrazione dell&apos;altro piede %1 aggiunta: simmetria sinistra-destra, durata del passo e doppio appoggio</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="967"/>
        <source>The other foot&apos;s recording %1 added: left-right symmetry of the means (the feet do not keep one rhythm: no step time or double support)</source>
        <translation>Registrazione dell&apos;altro piede %1 aggiunta: simmetria sinistra-destra delle medie (i piedi non tengono un unico ritmo: niente durata del passo né doppio appoggio)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="971"/>
        <source>The other foot&apos;s recording %1 added: left-right symmetry of the means (the two recordings are not on one clock: no step time or double support)</source>
        <translation>Registrazione dell&apos;altro piede %1 aggiunta: simmetria sinistra-destra delle medie (le due registrazioni non sono su un unico orologio: niente durata del passo né doppio appoggio)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="991"/>
        <source>%1 is a %2 recording; the other foot&apos;s (%3) is needed</source>
        <translation>%1 è una registrazione %2; serve quella dell&apos;altro piede (%3)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1020"/>
        <source>add the other foot&apos;s recording first</source>
        <translation>aggiungi prima la registrazione dell&apos;altro piede</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1038"/>
        <source>Showing %1; %2 is compared with it</source>
        <translation>Mostrato %1; %2 è confrontato con esso</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1043"/>
        <source>The other foot&apos;s recording of this walk</source>
        <translation>La registrazione dell&apos;altro piede di questo cammino</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1048"/>
        <source>Other foot</source>
        <translation>Altro piede</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1048"/>
        <source>The other foot&apos;s recording was not used: %1</source>
        <translation>La registrazione dell&apos;altro piede non è stata usata: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1055"/>
        <source>&lt;b&gt;Left / right&lt;/b&gt;: %1</source>
        <translation>&lt;b&gt;Sinistra / destra&lt;/b&gt;: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1091"/>
        <source>select a stride first</source>
        <translation>seleziona prima un ciclo</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1097"/>
        <source>this stride has no such event</source>
        <translation>questo ciclo non ha questo evento</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1141"/>
        <source>no analysis to report</source>
        <translation>nessuna analisi da refertare</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1161"/>
        <source>no analysis to export</source>
        <translation>nessuna analisi da esportare</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1183"/>
        <source>no recording open</source>
        <translation>nessuna registrazione aperta</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1198"/>
        <source>Export the report</source>
        <translation>Esporta il referto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1198"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1202"/>
        <source>Report</source>
        <translation>Referto</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1202"/>
        <source>The report could not be written: %1</source>
        <translation>Impossibile scrivere il referto: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1204"/>
        <source>Report written to %1</source>
        <translation>Referto scritto in %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1209"/>
        <source>Export the stride table</source>
        <translation>Esporta la tabella dei cicli</translation>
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
        <translation>Impossibile scrivere i file CSV: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1215"/>
        <source>Stride table and summary written beside %1</source>
        <translation>Tabella dei cicli e riepilogo scritti accanto a %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1220"/>
        <source>BIDS dataset folder</source>
        <translation>Cartella del dataset BIDS</translation>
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
        <translation>Etichetta del soggetto (lettere e cifre):</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1228"/>
        <source>The BIDS files could not be written: %1</source>
        <translation>Impossibile scrivere i file BIDS: %1</translation>
    </message>
    <message>
        <location filename="../ui/review_page.cpp" line="1230"/>
        <source>BIDS motion files written to %1</source>
        <translation>File BIDS motion scritti in %1</translation>
    </message>
</context>
<context>
    <name>passo::ReviewSession</name>
    <message>
        <location filename="../ui/review_session.cpp" line="85"/>
        <source>move heel strike of stride %1 to %2 s</source>
        <translation>sposta il contatto del tallone del ciclo %1 a %2 s</translation>
    </message>
    <message>
        <location filename="../ui/review_session.cpp" line="86"/>
        <source>move toe-off of stride %1 to %2 s</source>
        <translation>sposta il distacco delle dita del ciclo %1 a %2 s</translation>
    </message>
    <message>
        <location filename="../ui/review_session.cpp" line="100"/>
        <source>exclude stride %1</source>
        <translation>escludi il ciclo %1</translation>
    </message>
    <message>
        <location filename="../ui/review_session.cpp" line="100"/>
        <source>include stride %1</source>
        <translation>includi il ciclo %1</translation>
    </message>
</context>
<context>
    <name>passo::SegmentStrideTableModel</name>
    <message>
        <location filename="../ui/segment_stride_table_model.cpp" line="65"/>
        <source>Flags</source>
        <translation>Segnalazioni</translation>
    </message>
</context>
<context>
    <name>passo::SignalChart</name>
    <message>
        <location filename="../ui/signal_chart.cpp" line="26"/>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
    </message>
</context>
<context>
    <name>passo::StreamPage</name>
    <message>
        <location filename="../ui/calibration_wizard.cpp" line="75"/>
        <source>Skip: the device is factory-calibrated</source>
        <translation>Salta: il dispositivo è calibrato in fabbrica</translation>
    </message>
</context>
<context>
    <name>passo::StrideTableModel</name>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="76"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="76"/>
        <source>yes</source>
        <translation>sì</translation>
    </message>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="89"/>
        <source>Flags</source>
        <translation>Segnalazioni</translation>
    </message>
    <message>
        <location filename="../ui/stride_table_model.cpp" line="90"/>
        <source>In summary</source>
        <translation>Nel riepilogo</translation>
    </message>
</context>
<context>
    <name>passo::StrideTrendChart</name>
    <message>
        <location filename="../ui/stride_trend_chart.cpp" line="20"/>
        <source>Stride parameters over the walk</source>
        <translation>Parametri del ciclo lungo il cammino</translation>
    </message>
    <message>
        <location filename="../ui/stride_trend_chart.cpp" line="100"/>
        <source>Time (s)</source>
        <translation>Tempo (s)</translation>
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
        <translation>Parametri principali nelle visite</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="111"/>
        <source>Left / right symmetry index over the visits (%: + the left greater, 0 symmetric)</source>
        <translation>Indice di simmetria sinistra / destra nelle visite (%: + il sinistro maggiore, 0 simmetrico)</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="180"/>
        <source>SI (%)</source>
        <translation>IS (%)</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="200"/>
        <source>symmetric</source>
        <translation>simmetrico</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="212"/>
        <source>Date</source>
        <translation>Data</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="212"/>
        <source>Protocol</source>
        <translation>Protocollo</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="214"/>
        <source>%1, left / right (SI %)</source>
        <translation>%1, sinistra / destra (SI %)</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="215"/>
        <source>Algorithm</source>
        <translation>Algoritmo</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="54"/>
        <source>Visit</source>
        <translation>Visita</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="151"/>
        <source>m, m/s, s</source>
        <translation>m, m/s, s</translation>
    </message>
    <message>
        <location filename="../ui/visits_view.cpp" line="228"/>
        <source>not analysed</source>
        <translation>non analizzato</translation>
    </message>
</context>
</TS>
